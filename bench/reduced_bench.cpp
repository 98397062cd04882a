// One exchange interval of the reduced cargo models (docs/models/reduced_cargo.md), the cost a
// coupled run, the TCP server or the FMU pays per interval: the cube's liquid with two modes
// along and two across, and its granular bed, under a 1 ms interval of a lane-change-like tank
// motion (lateral acceleration, roll and yaw rates). Issue 15 asks for under 5 us.
#include "cargodyn/cargo/reduced_granular_model.hpp"
#include "cargodyn/cargo/reduced_liquid_model.hpp"
#include "cargodyn/cargo/sloshing_theory.hpp"
#include "cargodyn/geometry/tank_builders.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace cargodyn;

constexpr double mass = 10000.0;

cargo::CargoProperties twin(const Vec3& centre) {
    cargo::CargoProperties p;
    p.mass = mass;
    p.centre_of_gravity = centre;
    p.inertia = Vec3(4000.0, 20000.0, 22000.0).asDiagonal();
    return p;
}

/// The motion at time t: a 0.4 Hz lateral acceleration of 3 m/s^2 with the roll and yaw it brings.
TankMotion motion_at(double t) {
    TankMotion m;
    const double w = 2.0 * M_PI * 0.4;
    m.acceleration = Vec3(0.0, 3.0 * std::sin(w * t), 0.0);
    m.angular_velocity = Vec3(0.05 * std::cos(w * t), 0.0, 0.2 * std::sin(w * t));
    m.angular_acceleration = Vec3(-0.05 * w * std::sin(w * t), 0.0, 0.2 * w * std::cos(w * t));
    const double roll = 0.05 / w * std::sin(w * t);
    m.rotation_tank_to_world = Eigen::AngleAxisd(roll, Vec3::UnitX()).toRotationMatrix();
    m.orientation = Quat(m.rotation_tank_to_world);
    return m;
}

template <class Model>
void run_intervals(benchmark::State& state, Model& model) {
    const double h = 1e-3;
    double t = 0.0;
    for (auto _ : state) {
        cargo::TankMotionInterval iv{t, t + h, motion_at(t), motion_at(t + h)};
        benchmark::DoNotOptimize(model.advance(iv));
        t += h;
    }
    state.counters["us_per_interval"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6, benchmark::Counter::kIsRate |
                                                                               benchmark::Counter::kInvert);
}

void BM_ReducedLiquidInterval(benchmark::State& state) {
    cargo::SloshCompartment c;
    c.centre = Vec3(0.0, 0.0, -0.25);
    c.mass = mass;
    c.along = cargo::rectangular_tank_modes(4.8, 0.99, mass, 2, standard_gravity);
    c.across = cargo::rectangular_tank_modes(2.1, 0.99, mass, 2, standard_gravity);
    for (auto* modes : {&c.along, &c.across})
        for (auto& m : *modes) m.damping_ratio = 0.02;
    cargo::ReducedLiquidModel model(twin(c.centre), {c}, geometry::make_box_tank(4.8, 2.1, 1.5, 1, 0.0));
    run_intervals(state, model);
}
BENCHMARK(BM_ReducedLiquidInterval);

void BM_ReducedGranularInterval(benchmark::State& state) {
    cargo::HeapCompartment c;
    c.centre = Vec3(0.0, 0.0, -0.42);
    c.mass = mass;
    c.length = 4.8, c.width = 2.1, c.height = 1.5, c.depth = 0.66, c.surface_height = 0.33;
    cargo::HeapParameters p;
    p.repose_angle_across_deg = 10.0;  // the bed flows in this motion
    cargo::ReducedGranularModel model(twin(c.centre), {c}, p, geometry::make_box_tank(4.8, 2.1, 1.5, 1, 0.0));
    run_intervals(state, model);
}
BENCHMARK(BM_ReducedGranularInterval);

}  // namespace

BENCHMARK_MAIN();
