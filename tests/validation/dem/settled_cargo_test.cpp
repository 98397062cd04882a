// A granular cargo filled from a lattice and settled in a closed box: the static wrench on the
// tank, the steady wrench under constant deceleration, and reproducibility across thread counts.
// References: statics (the walls carry the weight, W = m g, and a symmetric fill gives no net
// horizontal force or moment); d'Alembert for a cargo at rest in a decelerating tank,
// F = m (g - a). Tolerances from issue 2: 0.5 % of W (W L for torques), 2 % for m a.
#include "cargodyn/cargo/lattice_fill.hpp"
#include "cargodyn/cargo/prescribed_motion.hpp"
#include "support/dem_scene.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <map>

namespace cargodyn {
namespace {

constexpr double length = 0.2, width = 0.1, height = 0.1;

cargo::ParticleCargo settled_box(int threads = 0) {
    if (threads > 0) omp_set_num_threads(threads);
    dem::Material m;  // the benchmark material: E = 5 MPa, nu 0.3, e 0.5, mu 0.5
    const auto tank = geometry::make_box_tank(length, width, height, 1, 0.0);
    cargo::FillSpec fill;
    fill.radius = 0.005;
    fill.density = m.density;
    fill.fill_fraction = 0.5;
    auto set = cargo::fill_lattice(tank, fill);
    auto config = test::config_for(m, "hertz_mindlin");
    const double dt = dem::stable_time_step(config, fill.radius, 0.1);
    cargo::ParticleCargo cargo(tank, std::move(set), config, dt);
    cargo::SettlingParams params;
    params.max_time = 1.0;
    const auto result = cargo::settle(cargo, params);
    EXPECT_TRUE(result.converged) << "settling did not converge in " << result.time << " s";
    return cargo;
}

/// One settled bed shared by the tests that only read it (copied, so each test starts alike).
const cargo::ParticleCargo& shared_bed() {
    static const cargo::ParticleCargo bed = settled_box();
    return bed;
}

TEST(SettledCargo, WrenchAtRestIsTheWeight) {
    auto cargo = shared_bed();
    const double weight = particles::total_mass(cargo.particles()) * standard_gravity;
    ASSERT_GT(cargo.particles().size(), 500u);
    // average over 0.1 s at rest
    const Wrench w = cargo.advance(0.1, test::at_rest);
    test::record_measuredf("%zu particles: F = (%.2g, %.2g, %.6g) W, T = (%.2g, %.2g, %.2g) W L; "
                           "max overlap %.2g %% of r",
                           cargo.particles().size(), w.force.x() / weight, w.force.y() / weight,
                           w.force.z() / weight, w.torque.x() / (weight * length),
                           w.torque.y() / (weight * length), w.torque.z() / (weight * length),
                           100.0 * cargo.dem().max_overlap() / 0.005);
    EXPECT_NEAR(w.force.z(), -weight, 0.005 * weight);
    EXPECT_NEAR(w.force.x(), 0.0, 0.005 * weight);
    EXPECT_NEAR(w.force.y(), 0.0, 0.005 * weight);
    EXPECT_NEAR(w.torque.x(), 0.0, 0.005 * weight * length);
    EXPECT_NEAR(w.torque.y(), 0.0, 0.005 * weight * length);
    EXPECT_NEAR(w.torque.z(), 0.0, 0.005 * weight * length);
    EXPECT_LT(cargo.dem().max_overlap(), 0.05 * 0.005) << "overlap below 5 % of the radius";
}

// Settled means at rest: left alone without the boosted damping for 0.2 s, the particles move
// less than 1 % of their radius on average (a bed still flowing at the 0.1 m/s that stopping at a
// kinetic-energy maximum once left would move 20 mm, four radii). A loose grain on the surface may
// still drop into a hole (measured: largest 1 mm, mean 0.02 mm).
TEST(SettledCargo, SettledBedStaysStill) {
    auto cargo = shared_bed();
    std::map<std::uint64_t, Vec3> before;  // by id: the set is re-sorted by cell as it runs
    for (std::size_t i = 0; i < cargo.particles().size(); ++i)
        before[cargo.particles().id[i]] = cargo.particles().x[i];
    cargo.advance(cargo.time() + 0.2, test::at_rest);
    double moved = 0.0, mean = 0.0;
    const std::size_t n = cargo.particles().size();
    for (std::size_t i = 0; i < n; ++i) {
        const double d = (cargo.particles().x[i] - before.at(cargo.particles().id[i])).norm();
        moved = std::max(moved, d);
        mean += d / static_cast<double>(n);
    }
    test::record_measuredf("mean %.2g mm (%.2g %% of r), largest %.3g mm, KE %.2g J", 1e3 * mean,
                           100.0 * mean / 0.005, 1e3 * moved,
                           particles::kinetic_energy(cargo.particles()));
    EXPECT_LT(mean, 0.01 * 0.005);
}

TEST(SettledCargo, ConstantDecelerationGivesMassTimesDeceleration) {
    auto cargo = shared_bed();
    const double mass = particles::total_mass(cargo.particles());
    const double a = 3.0;  // below mu g, the bed shifts and then rides with the tank
    auto braking = cargo::make_constant_acceleration(Vec3(-a, 0, 0), 0.05, Vec3(10, 0, 0));
    const auto motion = [&](double t) { return braking->at(t); };
    cargo.advance(0.4, motion);  // transient: the bed shifts forward and settles
    const Wrench w = cargo.advance(0.6, motion);
    test::record_measuredf("F_x / (m a) = %.5f, F_z / (m g) = %.5f", w.force.x() / (mass * a),
                           -w.force.z() / (mass * standard_gravity));
    EXPECT_NEAR(w.force.x(), mass * a, 0.02 * mass * a);
    EXPECT_NEAR(w.force.z(), -mass * standard_gravity, 0.02 * mass * standard_gravity);
}

TEST(SettledCargo, ThreadCountChangesNothing) {
    const int available = omp_get_max_threads();
    auto one = settled_box(1);
    auto two = settled_box(2);
    omp_set_num_threads(available);
    ASSERT_EQ(one.particles().size(), two.particles().size());
    // fixed summation order: identical bits, which is stronger than "within round-off"
    for (std::size_t i = 0; i < one.particles().size(); ++i)
        ASSERT_EQ(one.particles().x[i], two.particles().x[i]) << "particle " << i;
    EXPECT_EQ(one.wrench().force, two.wrench().force);
    // two threads did run: shares crossed from one thread's block into the other's
    EXPECT_EQ(one.dem().cross_share_count(), 0u);
    EXPECT_GT(two.dem().cross_share_count(), 0u) << "the second run used one thread only";
    test::record_measuredf("identical bits (%zu particles; %zu shares crossed threads at 2)",
                           one.particles().size(),
                           static_cast<std::size_t>(two.dem().cross_share_count()));
}

}  // namespace
}  // namespace cargodyn
