// make_frame_loads: the tank motion and world gravity expressed in the tank frame, which is what
// the particle integrators see. Reference: the rotation's definition (tank axes are the columns
// of R, a world vector v has tank components R^T v); for a tank rolled by phi (right side down,
// docs/forces.md) gravity in the tank frame is (0, -g sin phi, -g cos phi): the cargo is pulled
// towards the lowered right side. Tolerance: round-off.
#include "cargodyn/core/rigid_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cargodyn {
namespace {

TEST(FrameLoads, ARolledTankFeelsGravityTowardsItsLowerSide) {
    const double phi = 0.2;
    TankMotion m;
    m.rotation_tank_to_world = Eigen::AngleAxisd(phi, Vec3::UnitX()).toRotationMatrix();
    const FrameLoads f = make_frame_loads(m, Vec3(0, 0, -standard_gravity));
    EXPECT_NEAR(f.gravity_tank.x(), 0.0, 1e-15);
    EXPECT_NEAR(f.gravity_tank.y(), -standard_gravity * std::sin(phi), 1e-12);
    EXPECT_NEAR(f.gravity_tank.z(), -standard_gravity * std::cos(phi), 1e-12);
}

TEST(FrameLoads, EveryWorldVectorIsTurnedIntoTankAxes) {
    TankMotion m;
    m.rotation_tank_to_world = (Eigen::AngleAxisd(0.7, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.1, Vec3::UnitY()) *
                                Eigen::AngleAxisd(0.3, Vec3::UnitX()))
                                   .toRotationMatrix();
    m.acceleration = Vec3(-4.0, 1.0, 0.5);
    m.angular_velocity = Vec3(0.1, -0.2, 0.3);
    m.angular_acceleration = Vec3(1.0, 2.0, -3.0);
    const Vec3 g(0, 0, -standard_gravity);
    const FrameLoads f = make_frame_loads(m, g);
    const Mat3& r = m.rotation_tank_to_world;
    // turned back into world axes, each gives the world vector again
    EXPECT_LT((r * f.gravity_tank - g).norm(), 1e-12);
    EXPECT_LT((r * f.acceleration_tank - m.acceleration).norm(), 1e-12);
    EXPECT_LT((r * f.angular_velocity_tank - m.angular_velocity).norm(), 1e-12);
    EXPECT_LT((r * f.angular_acceleration_tank - m.angular_acceleration).norm(), 1e-12);
    // lengths are kept
    EXPECT_NEAR(f.acceleration_tank.norm(), m.acceleration.norm(), 1e-12);
}

TEST(Wrench, RotateTurnsForceAndTorqueAlike) {
    const Mat3 r = Eigen::AngleAxisd(0.5 * M_PI, Vec3::UnitZ()).toRotationMatrix();
    const Wrench w = rotate(r, Wrench{Vec3(1, 0, 0), Vec3(0, 2, 0)});
    EXPECT_LT((w.force - Vec3(0, 1, 0)).norm(), 1e-15);
    EXPECT_LT((w.torque - Vec3(-2, 0, 0)).norm(), 1e-15);
}

}  // namespace
}  // namespace cargodyn
