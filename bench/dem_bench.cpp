// DEM benchmark: a settled bed in a closed 1.0 x 0.5 x 0.5 m box, the case of
// shared/peer-bench/liggghts (in.prep, in.bench): spheres r = 5 mm, rho = 2500 kg/m^3 on a
// jittered simple-cubic lattice (12.5 mm), Hertz-Mindlin with tangential history, e = 0.5,
// mu = 0.5, E = 5 MPa, nu = 0.3; settled at dt = 5e-5 s, timed at dt = 1e-5 s.
// Prints microseconds per particle-step (loop wall time / (particles x steps)) and stage shares.
#include "cargodyn/cargo/particle_cargo.hpp"
#include "cargodyn/geometry/tank_builders.hpp"
#include "cargodyn/io/checkpoint.hpp"

#include <benchmark/benchmark.h>
#include <fmt/core.h>
#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

namespace {

using namespace cargodyn;

/// CARGODYN_BENCH_STAGED=1: the default benchmark times the reference (staged) step (A/B runs).
bool staged_from_env() {
    const char* v = std::getenv("CARGODYN_BENCH_STAGED");
    return v && std::string(v) == "1";
}

/// CARGODYN_BENCH_SCALAR_PAIRS=1: the reference step with its scalar pair loop (A/B runs).
bool scalar_pairs_from_env() {
    const char* v = std::getenv("CARGODYN_BENCH_SCALAR_PAIRS");
    return v && std::string(v) == "1";
}

dem::DemConfig bench_config() {
    dem::Material m;
    m.density = 2500.0;
    m.parameters<dem::HertzMindlin>().young_modulus = 5e6;
    m.parameters<dem::HertzMindlin>().poisson_ratio = 0.3;
    m.restitution = 0.5;
    m.friction = m.wall_friction = 0.5;
    dem::DemConfig c;
    c.materials = {m};
    c.law = "hertz_mindlin";
    c.skin = 0.002;  // as LIGGGHTS "neighbor 0.002 bin"
    return c;
}

/// The step the benchmark times: the production step, or the reference step when asked.
void choose_step(cargo::ParticleCargo& cargo, bool staged) {
    if (scalar_pairs_from_env())
        cargo.use_reference_step(dem::ReferencePairs::scalar);
    else if (staged)
        cargo.use_reference_step(dem::ReferencePairs::batched);
}

/// The lattice of in.prep: layers of 80 x 40 sites, plus a partial layer of 800.
particles::ParticleSet bench_lattice(int layers) {
    particles::ParticleSet set;
    std::mt19937_64 rng(15485863);
    std::uniform_real_distribution<double> jitter(-0.001, 0.001);
    const Vec3 corner(-0.5, -0.25, -0.25);  // the tank is centred on the origin
    auto add = [&](int i, int j, int k) {
        const Vec3 p = corner + 0.0125 * Vec3(i + 0.5, j + 0.5, k + 0.5);
        set.add(p + Vec3(jitter(rng), jitter(rng), jitter(rng)), 0.005, 2500.0);
    };
    for (int k = 0; k < layers; ++k)
        for (int j = 0; j < 40; ++j)
            for (int i = 0; i < 80; ++i) add(i, j, k);
    for (int j = 0; j < 40; ++j)
        for (int i = 0; i < 20; ++i) add(i, j, layers);
    return set;
}

std::filesystem::path cache_dir() {
    const char* home = std::getenv("HOME");
    auto dir = std::filesystem::path(home ? home : "/tmp") / ".cache" / "cargodyn-bench";
    std::filesystem::create_directories(dir);
    return dir;
}

/// The settled bed, cached on disk (settling 100k spheres takes minutes).
cargo::ParticleCargo settled_bed(int layers, int settle_steps, bool staged) {
    const auto tank = geometry::make_box_tank(1.0, 0.5, 0.5, 1, 0.0);
    const auto file = cache_dir() / fmt::format("bed_{}_{}.ckpt", layers, settle_steps);
    if (std::filesystem::exists(file)) {
        auto c = io::read_checkpoint(file);
        cargo::ParticleCargo cargo(tank, c.particles, bench_config(), 1e-5);
        io::restore_checkpoint(cargo, std::move(c));
        choose_step(cargo, staged);
        return cargo;
    }
    cargo::ParticleCargo cargo(tank, bench_lattice(layers), bench_config(), 5e-5);
    const auto rest = [](double) { return TankMotion{}; };
    cargo.advance(settle_steps * 5e-5, rest);
    io::write_checkpoint(file, cargo, "bench bed");
    auto c = io::read_checkpoint(file);
    cargo::ParticleCargo timed(tank, c.particles, bench_config(), 1e-5);
    io::restore_checkpoint(timed, std::move(c));
    choose_step(timed, staged);
    return timed;
}

/// Times `steps` steps of the settled bed per iteration; counters: us per particle-step and the
/// share of each stage the step ran (the production step's loops, or the reference step's stages).
void time_bed(benchmark::State& state, int particles_k, int threads, bool staged) {
    const int layers = particles_k == 20 ? 6 : 31;
    const int settle_steps = particles_k == 20 ? 10000 : 14000;
    // CARGODYN_BENCH_STEPS: shorter runs for many interleaved A/B samples
    const char* steps_env = std::getenv("CARGODYN_BENCH_STEPS");
    const int steps = steps_env ? std::atoi(steps_env) : particles_k == 20 ? 2000 : 600;
    omp_set_num_threads(threads);
    auto bed = settled_bed(layers, settle_steps, staged);
    const auto rest = [](double) { return TankMotion{}; };
    // untimed until the first neighbour-list rebuild after the restore: a restart keeps the
    // checkpoint's particle order (bit-for-bit restarts), the rebuild re-sorts by cell, as
    // every later rebuild of a run does
    const std::size_t builds = bed.dem().neighbors().build_count();
    for (int k = 0; k < 100 && bed.dem().neighbors().build_count() == builds; ++k)
        bed.advance(bed.time() + 50 * 1e-5, rest);
    const double n = static_cast<double>(bed.particles().size());
    double seconds = 0.0, particle_steps = 0.0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        bed.advance(bed.time() + steps * 1e-5, rest);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        state.SetIterationTime(s);
        seconds += s;
        particle_steps += n * steps;
    }
    state.counters["particles"] = n;
    state.counters["us_per_particle_step"] = seconds / particle_steps * 1e6;
    state.counters["contacts_per_particle"] = 2.0 * bed.dem().contact_count() / n;
    double total = 0.0;
    for (double s : bed.dem().stage_seconds()) total += s;
    for (int k = 0; k < static_cast<int>(dem::Stage::count); ++k)
        if (const double s = bed.dem().stage_seconds()[k]; s > 0.0)
            state.counters[fmt::format("share_{}", dem::stage_name(static_cast<dem::Stage>(k)))] =
                s / total;
}

/// The production step: the figure compared with LIGGGHTS.
void settled_bed_benchmark(benchmark::State& state) {
    time_bed(state, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
             staged_from_env());
}

/// The reference step, one loop per stage: where a step spends its time (neighbour list, pair and
/// wall forces, integration and body forces, check), the breakdown of docs/benchmarks.md.
void stage_profile_benchmark(benchmark::State& state) {
    time_bed(state, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), true);
}

}  // namespace

BENCHMARK(settled_bed_benchmark)
    ->ArgsProduct({{20, 100}, {1, 2}})
    ->ArgNames({"kparticles", "threads"})
    ->UseManualTime()
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(2)
    ->ReportAggregatesOnly(false);

BENCHMARK(stage_profile_benchmark)
    ->ArgsProduct({{20}, {1}})
    ->ArgNames({"kparticles", "threads"})
    ->UseManualTime()
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(1);

BENCHMARK_MAIN();
