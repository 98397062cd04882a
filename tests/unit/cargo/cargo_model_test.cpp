// The one cargo interface, model by model: the rigid cargo's wrench against Newton-Euler, and for
// the granular model the promises a co-simulation master relies on (a clone and a restored state
// continue bit for bit; one exchange interval is advance_to over the interpolated motion).
#include "cargodyn/cargo/granular_cargo_model.hpp"
#include "cargodyn/cargo/lattice_fill.hpp"
#include "cargodyn/cargo/rigid_cargo_model.hpp"
#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/tank_builders.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>

namespace cargodyn::cargo {
namespace {

const Vec3 g(0.0, 0.0, -standard_gravity);

bool same_bits(const Wrench& a, const Wrench& b) {
    for (int k = 0; k < 3; ++k)
        if (std::bit_cast<std::uint64_t>(a.force[k]) != std::bit_cast<std::uint64_t>(b.force[k]) ||
            std::bit_cast<std::uint64_t>(a.torque[k]) != std::bit_cast<std::uint64_t>(b.torque[k]))
            return false;
    return true;
}

CargoProperties offset_cargo() {
    CargoProperties p;
    p.mass = 1000.0;
    p.centre_of_gravity = Vec3(0.2, -0.1, -0.3);
    p.inertia = Vec3(300.0, 500.0, 400.0).asDiagonal();
    return p;
}

// Reference: a body welded to a frame that accelerates at a without turning feels
// F = m (g - a) at its centre, T = r_c x F about the reference point. Tolerance: round-off.
TEST(RigidCargoModel, UnderConstantAccelerationGivesNewtonsWrench) {
    const CargoProperties p = offset_cargo();
    RigidCargoModel model(p, geometry::make_box_tank(1.0, 1.0, 1.0, 1, 0.0));
    const Vec3 a(-5.0, 1.0, 0.0);
    const auto motion = [&](double t) {
        TankMotion m;
        m.acceleration = a;
        m.velocity = a * t;
        m.position = 0.5 * a * t * t;
        return m;
    };
    const CargoWrench w = model.advance_to(0.1, motion);
    const Vec3 force = p.mass * (g - a);
    EXPECT_LT((w.world.force - force).norm(), 1e-9 * force.norm());
    EXPECT_LT((w.world.torque - p.centre_of_gravity.cross(force)).norm(), 1e-9 * force.norm());
    EXPECT_LT((w.tank.force - w.world.force).norm(), 1e-9 * force.norm());  // no rotation
    EXPECT_DOUBLE_EQ(model.time(), 0.1);
}

// Reference: spinning at a constant rate w about z through the reference point, the centre
// needs the centripetal force -m w x (w x r_c) and the inertia the gyroscopic torque
// w x (J w) = 0 for w along a principal axis; the cargo pushes with the opposite. Tolerance:
// Simpson's rule is exact for this motion up to round-off of the rotated terms.
TEST(RigidCargoModel, SpinningGivesTheCentripetalForce) {
    const CargoProperties p = offset_cargo();
    RigidCargoModel model(p, geometry::make_box_tank(1.0, 1.0, 1.0, 1, 0.0));
    const double rate = 0.8;  // [rad/s]
    const auto motion = [&](double t) {
        TankMotion m;
        m.angular_velocity = Vec3(0.0, 0.0, rate);
        m.rotation_tank_to_world = Eigen::AngleAxisd(rate * t, Vec3::UnitZ()).toRotationMatrix();
        return m;
    };
    const double t_end = 1e-3;
    const CargoWrench w = model.advance_to(t_end, motion);
    // in the tank frame the centripetal term is constant: -m w x (w x r_c) is the centre's
    // acceleration, so the cargo pushes with m (R^T g - w x (w x r_c))
    const Vec3 omega(0.0, 0.0, rate);
    const Vec3 expected = p.mass * (g - omega.cross(omega.cross(p.centre_of_gravity)));
    EXPECT_LT((w.tank.force - expected).norm(), 1e-9 * expected.norm());
}

TEST(RigidCargoModel, AnIntervalGivesTheCouplersBaselineBitForBit) {
    const CargoProperties p = offset_cargo();
    RigidCargoModel model(p, geometry::make_box_tank(1.0, 1.0, 1.0, 1, 0.0));
    TankMotionInterval iv;
    iv.t_begin = 0.0;
    iv.t_end = 1e-3;
    iv.begin.acceleration = Vec3(-2.0, 0.5, 0.1);
    iv.end.acceleration = Vec3(-3.0, 0.6, 0.0);
    iv.end.angular_velocity = Vec3(0.01, 0.02, 0.0);
    iv.end.angular_acceleration = Vec3(10.0, 20.0, 0.0);
    EXPECT_TRUE(same_bits(model.advance(iv), mean_rigid_cargo_wrench(p, iv, g)));
    // the state is the clock: saved and restored into a clone it continues from the same time
    const auto copy = model.clone();
    copy->restore_state(model.save_state());
    EXPECT_EQ(copy->time(), iv.t_end);
    EXPECT_THROW(copy->restore_state(std::vector<std::uint8_t>(3)), SimulationError);
}

/// About 60 spheres settled in a small box, linear law, one thread.
std::unique_ptr<ParticleCargo> small_granular_cargo() {
    const auto tank = geometry::make_box_tank(0.3, 0.2, 0.2, 1, 0.0);
    FillSpec fill;
    fill.radius = 0.02;
    fill.fill_fraction = 0.4;
    dem::DemConfig config;
    config.law = "linear_spring_dashpot";
    config.materials[0].parameters<dem::LinearSpringDashpot>().normal_stiffness = 2e4;
    auto cargo = std::make_unique<ParticleCargo>(tank, fill_lattice(tank, fill), config, 2e-4);
    SettlingParams settling;
    settling.max_time = 0.3;
    settle(*cargo, settling);
    return cargo;
}

TankMotion braking(double t) {
    TankMotion m;
    m.acceleration = Vec3(-4.0, 0.0, 0.0);
    m.velocity = m.acceleration * t;
    m.position = 0.5 * m.acceleration * t * t;
    return m;
}

TEST(GranularCargoModel, ACloneAndARestoredStateContinueBitForBit) {
    GranularCargoModel model(small_granular_cargo());
    model.advance_to(0.05, braking);  // moving, with contact history
    const auto clone = model.clone();
    auto restored = model.clone();
    restored->advance_to(0.08, braking);  // somewhere else, then back to the saved state
    restored->restore_state(model.save_state());
    ASSERT_EQ(clone->time(), model.time());
    ASSERT_EQ(restored->time(), model.time());
    for (double t : {0.07, 0.09, 0.11}) {
        const CargoWrench a = model.advance_to(t, braking);
        const CargoWrench b = clone->advance_to(t, braking);
        const CargoWrench c = restored->advance_to(t, braking);
        ASSERT_TRUE(same_bits(a.world, b.world) && same_bits(a.tank, b.tank)) << "clone, t = " << t;
        ASSERT_TRUE(same_bits(a.world, c.world) && same_bits(a.tank, c.tank)) << "restored, t = " << t;
    }
    EXPECT_GT(model.kinetic_energy(), 0.0);  // the bed did move: the comparison is not at rest
}

TEST(GranularCargoModel, AnIntervalIsAdvanceToOverTheInterpolatedMotion) {
    GranularCargoModel a(small_granular_cargo());
    const auto b = a.clone();
    TankMotionInterval iv;
    iv.t_begin = 0.0;
    iv.t_end = 2e-3;
    iv.begin = braking(0.0);
    iv.end = braking(2e-3);
    iv.end.angular_velocity = Vec3(0.0, 0.05, 0.0);
    const Wrench world = a.advance(iv);
    const CargoWrench both = b->advance_to(iv.t_end, [&](double t) { return interpolate(iv, t); });
    EXPECT_TRUE(same_bits(world, both.world));
    // an interval that does not start at the model's time is refused
    iv.t_begin = 1.0;
    iv.t_end = 1.001;
    EXPECT_THROW(a.advance(iv), SimulationError);
}

// Reference: statics. At rest the settled bed's mean wall wrench is its weight, and the rigid
// twin built from its properties gives the same. Tolerance: 0.5 % (the bed still rings a little
// after 0.3 s of settling; measured 0.19 %).
TEST(GranularCargoModel, AtRestWeighsWhatItsRigidTwinWeighs) {
    GranularCargoModel particles(small_granular_cargo());
    RigidCargoModel twin(particles.properties(), *particles.tank());
    const auto rest = [](double) { return TankMotion{}; };
    const CargoWrench w = particles.advance_to(0.1, rest);
    const CargoWrench r = twin.advance_to(0.1, rest);
    test::record_measuredf("at rest %.2f %% (particles %.6g N, rigid twin %.6g N)",
                           100.0 * std::abs(w.world.force.z() / r.world.force.z() - 1.0),
                           w.world.force.z(), r.world.force.z());
    EXPECT_NEAR(w.world.force.z(), r.world.force.z(), 5e-3 * std::abs(r.world.force.z()));
    EXPECT_NEAR(r.world.force.z(), -particles.properties().mass * standard_gravity, 1e-9);
}

}  // namespace
}  // namespace cargodyn::cargo
