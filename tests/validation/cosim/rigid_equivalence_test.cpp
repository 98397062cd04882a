// A cargo that cannot slosh, coupled through the Coupler, must give the truck that carries the
// equivalent rigid body: one sphere pressed by all six walls of its box (k_n = 1e9 N/m, preload
// 2 mm), 0.6 m ahead, 0.1 m left of and 0.4 m below the tank reference point, so that force and
// torque both travel. Braking with load case 2 from 20 m/s, 2.5 s.
// Reference: the same truck with the sphere's mass, centre and inertia as its welded cargo body.
// Two couplings: the rigid split (truck carries the twin, gets particle - rigid; 10 t sphere) and
// the whole wrench (truck carries a body of 1e-6 of the mass, gets all; 2 t sphere, since the
// explicit whole-wrench exchange diverges above about 4.5 t on this truck, the added-mass limit).
// Tolerances: the sphere follows the tank on 70 Hz springs, so it transmits m a with a dynamic
// error of about m a (f_excitation / 70 Hz)^2, and the held wrench lags one interval (1 ms).
// Measured (split / whole): speed 1.3e-4 / 1.6e-3 m/s, pitch 1.5e-6 / 3.5e-6 rad, axle loads
// 17 / 15 N. Bounds: 2.5e-4 of the entry speed (5 mm/s), 1e-3 of the peak pitch, 2e-3 of the peak
// load transfer (about 50 N). A torque dropped from the whole wrench, or 5 % of the rigid
// pitch torque left in the split, fails them by 10 to 100 times.

#include <gtest/gtest.h>

#include "support/measured.hpp"
#include "validation/cosim/cosim_scene.hpp"
#include <omp.h>

namespace cargodyn {
namespace {

using test::largest_difference;
using test::largest_value;

struct Comparison {
    double speed, pitch, roll, front_load, rear_load, lateral_acceleration;
};

Comparison compare(const vehicle::ManoeuvreResult& coupled, const vehicle::ManoeuvreResult& rigid) {
    Comparison c;
    c.speed = largest_difference(coupled, rigid, [](const auto& s) { return s.speed; });
    c.pitch = largest_difference(coupled, rigid, [](const auto& s) { return s.cardan.y(); });
    c.roll = largest_difference(coupled, rigid, [](const auto& s) { return s.cardan.x(); });
    c.front_load = largest_difference(coupled, rigid, test::front_axle_load);
    c.rear_load = largest_difference(coupled, rigid, test::rear_axle_load);
    c.lateral_acceleration =
        largest_difference(coupled, rigid, [](const auto& s) { return s.lateral_acceleration; });
    return c;
}

/// Peak change of the front axle load from its static value: the braking load transfer [N].
double peak_load_transfer(const vehicle::ManoeuvreResult& r) {
    const double at_rest = test::front_axle_load(r.samples.front());
    return largest_value(r, [&](const auto& s) { return test::front_axle_load(s) - at_rest; });
}

class RigidEquivalence : public ::testing::TestWithParam<bool> {};

TEST_P(RigidEquivalence, BrakingMatchesTheTruckWithTheRigidTwin) {
    constexpr double speed_tolerance = 2.5e-4;        // of the entry speed
    constexpr double relative_tolerance = 1e-3;       // of the peak pitch
    constexpr double load_relative_tolerance = 2e-3;  // of the peak load transfer
    const bool rigid_split = GetParam();
    omp_set_num_threads(1);  // one particle: a parallel region costs more than its work

    const vehicle::TruckParameters truck = test::truck_18t();
    const vehicle::ManoeuvreConfig braking = test::short_braking(2.5, 0.2, 2);
    // the whole wrench explicitly exchanged is stable only for a cargo lighter than the tank
    // side of the truck (added-mass limit, docs/cosim.md): 2 t there, the paper's 10 t with split
    test::SphereCargoSpec sphere;
    sphere.mass = rigid_split ? 10000.0 : 2000.0;
    cargo::GranularCargoModel cargo(
        std::make_unique<cargo::ParticleCargo>(test::make_sphere_cargo(sphere)));
    const cargo::CargoProperties properties = cargo.properties();
    ASSERT_EQ(properties.particles, 1u);

    cosim::CouplerConfig config;
    config.rigid_split = rigid_split;
    const test::CoupledRun coupled = test::run_coupled(truck, cargo, config, braking);
    const vehicle::ManoeuvreResult rigid = vehicle::run_manoeuvre(
        test::coupled_truck(truck, properties), braking, vehicle::DriverParameters{});

    const Comparison d = compare(coupled.result, rigid);
    const double peak_pitch = largest_value(rigid, [](const auto& s) { return s.cardan.y(); });
    const double transfer = peak_load_transfer(rigid);
    test::record_measuredf("speed %.2g m/s, pitch %.2g rad (peak %.3g), front %.3g N, rear %.3g N "
                           "(transfer %.3g kN)",
                           d.speed, d.pitch, peak_pitch, d.front_load, d.rear_load, 1e-3 * transfer);

    EXPECT_LT(d.speed, speed_tolerance * braking.entry_speed);
    EXPECT_LT(d.pitch, relative_tolerance * peak_pitch);
    EXPECT_LT(d.front_load, load_relative_tolerance * transfer);
    EXPECT_LT(d.rear_load, load_relative_tolerance * transfer);
    // not a comparison of two trucks at rest: the braking pitched the truck and moved the load
    EXPECT_GT(peak_pitch, 5e-3);
    EXPECT_GT(transfer, 2e4);
}

INSTANTIATE_TEST_SUITE_P(Coupler, RigidEquivalence, ::testing::Bool(), [](const auto& info) {
    return info.param ? "RigidSplit" : "WholeWrench";
});

}  // namespace
}  // namespace cargodyn
