// SPH benchmark: a collapsing water column (dam break, Martin & Moyce geometry n^2 = 2 with the
// column as wide as it is long) in a closed box 4a x a x 2.5a, a/dx = 29 (48,778 particles) and 46
// (194,672), dx = 1 cm, c0 = 20 m/s, Wendland C2 with h = 1.5 dx, boundary particles; the
// timed span starts 0.02 s (50k) or 0.005 s (200k) after release (the front is moving, lists
// rebuild). A third case is PySPH's own dam_break_3d without its obstacle (column 1.228 x 1.0 x
// 0.55 m in a 3.22 x 1.0 x 1.0 m tank, dx = 2 cm: 80,703 fluid particles as in PySPH, c0 = 33 m/s
// = 10 x sqrt(2 g H)), run side by side with ../shared/peer-bench/pysph.sh (docs/benchmarks_sph.md).
// Prints microseconds per particle-step (loop wall time / (fluid particles x steps); also over
// fluid and boundary particles), steps, and
// stage shares. Each step is one rate evaluation (the default Verlet step; two with the
// predictor-corrector).
#include "cargodyn/cargo/liquid_cargo.hpp"
#include "cargodyn/geometry/tank_builders.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>

namespace {

using namespace cargodyn;

cargo::LiquidCargo dam_break(int cells) {
    sph::SphConfig c;
    c.spacing = 0.01;
    c.speed_of_sound = 20.0;
    const double a = cells * c.spacing;
    const auto column_tank = geometry::make_box_tank(a, a, 2 * a, 1, 0.0);
    cargo::LiquidFillSpec spec;
    spec.depth = 2 * a;
    auto fill = cargo::fill_liquid(column_tank, c, spec);
    const Vec3 size(4 * a, a, 2.5 * a);
    for (Vec3& p : fill.particles.x) p += Vec3(-0.5 * size.x() + 0.5 * a, 0.0, -0.5 * size.z() + a);
    const auto tank = geometry::make_box_tank(size.x(), size.y(), size.z(), 1, 0.0);
    return cargo::LiquidCargo(tank, std::move(fill), c);
}

/// PySPH's dam_break_3d geometry (pysph/examples/_db_geometry.py, DamBreak3DGeometry) without
/// the obstacle, at its dx = 0.02 m.
cargo::LiquidCargo pysph_dam_break() {
    sph::SphConfig c;
    c.spacing = 0.02;
    c.speed_of_sound = 33.0;
    const Vec3 column(1.228, 1.0, 0.55), size(3.22, 1.0, 1.0);
    const auto column_tank = geometry::make_box_tank(column.x(), column.y(), column.z(), 1, 0.0);
    cargo::LiquidFillSpec spec;
    spec.depth = column.z();
    auto fill = cargo::fill_liquid(column_tank, c, spec);
    const Vec3 shift(-0.5 * size.x() + 0.5 * column.x(), 0.0, -0.5 * size.z() + 0.5 * column.z());
    for (Vec3& p : fill.particles.x) p += shift;
    const auto tank = geometry::make_box_tank(size.x(), size.y(), size.z(), 1, 0.0);
    return cargo::LiquidCargo(tank, std::move(fill), c);
}

void run_timed(benchmark::State& state, cargo::LiquidCargo& cargo, double warm_up, double span);

void dam_break_benchmark(benchmark::State& state) {
    const int particles_k = static_cast<int>(state.range(0));
    omp_set_num_threads(static_cast<int>(state.range(1)));
    auto cargo = dam_break(particles_k == 50 ? 29 : 46);
    run_timed(state, cargo, particles_k == 50 ? 0.02 : 0.005, particles_k == 50 ? 0.01 : 0.0025);
}

void pysph_case_benchmark(benchmark::State& state) {
    omp_set_num_threads(static_cast<int>(state.range(0)));
    auto cargo = pysph_dam_break();
    run_timed(state, cargo, 0.005, 0.003);
}

/// Advance `warm_up` [s], then time spans of `span` [s] as the benchmark's iterations.
void run_timed(benchmark::State& state, cargo::LiquidCargo& cargo, double warm_up, double span) {
    const auto rest = [](double) { return TankMotion{}; };
    cargo.advance(warm_up, rest);
    const double n = static_cast<double>(cargo.particles().size());
    double seconds = 0.0, particle_steps = 0.0;
    const auto stages_before = cargo.sph().stage_seconds();
    for (auto _ : state) {
        const std::size_t steps_before = cargo.steps_taken();
        const auto start = std::chrono::steady_clock::now();
        cargo.advance(cargo.time() + span, rest);
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        state.SetIterationTime(s);
        seconds += s;
        particle_steps += n * static_cast<double>(cargo.steps_taken() - steps_before);
    }
    state.counters["particles"] = n;
    state.counters["boundary_particles"] = static_cast<double>(cargo.sph().boundary().size());
    state.counters["steps"] = particle_steps / n;
    state.counters["us_per_particle_step"] = seconds / particle_steps * 1e6;
    // over fluid and boundary particles, the way PySPH's "all particles" figure counts
    const double all = n + static_cast<double>(cargo.sph().boundary().size());
    state.counters["us_per_all_particle_step"] = seconds / (particle_steps / n * all) * 1e6;
    state.counters["pairs_per_particle"] = cargo.sph().neighbors().pair_count() / n;
    const auto& after = cargo.sph().stage_seconds();
    double total = 0.0;
    for (int k = 0; k < static_cast<int>(sph::Stage::count); ++k)
        total += after[k] - stages_before[k];
    const auto share = [&](sph::Stage s) {
        const int k = static_cast<int>(s);
        return (after[k] - stages_before[k]) / total;
    };
    state.counters["share_neighbors"] = share(sph::Stage::update_neighbors);
    state.counters["share_pair_rates"] = share(sph::Stage::pair_rates);
    state.counters["share_walls"] = share(sph::Stage::wall_forces);
    state.counters["share_integration"] =
        share(sph::Stage::integrate) + share(sph::Stage::body_forces) + share(sph::Stage::check);
}

}  // namespace

BENCHMARK(dam_break_benchmark)
    ->ArgsProduct({{50, 200}, {1, 2}})
    ->ArgNames({"kparticles", "threads"})
    ->UseManualTime()
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(1);

BENCHMARK(pysph_case_benchmark)
    ->Arg(1)
    ->Arg(2)
    ->ArgNames({"threads"})
    ->UseManualTime()
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(1);

BENCHMARK_MAIN();
