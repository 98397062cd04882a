// A motion table ([motion] kind = "table") sampled from an analytic motion gives that motion
// back: position, velocity and acceleration by the cubic Hermite interpolation (slopes by central
// differences), the orientation by the Cardan convention of docs/forces.md
// (R = Rz(yaw) Ry(pitch) Rx(roll); roll > 0 lowers the right side, y < 0), and an angular
// velocity that is the derivative of that orientation.
// Tolerances: the interpolation's error at spacing h = 5 ms for a motion of angular frequency
// w = pi rad/s and amplitude A = 0.1 m is at most about A w^3 h^3 = 4e-7 m in position,
// A w^3 h^2 = 8e-5 m/s in velocity and A w^3 h = 0.016 m/s^2 in acceleration (the slopes are
// second-order, so the acceleration is first-order). Measured 5.5e-9 m, 7.2e-6 m/s and
// 0.013 m/s^2; the bounds are 2e-8 m, 3e-5 m/s and 0.04 m/s^2, so that an interpolation of a
// lower order (linear slopes, or none) fails.
#include "cargodyn/cargo/prescribed_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

namespace cargodyn::cargo {
namespace {

constexpr double w = std::numbers::pi;  // [rad/s]

Vec3 position(double t) { return Vec3(0.1 * std::sin(w * t), 0.05 * std::cos(w * t), 0.02 * t * t); }
Vec3 velocity(double t) { return Vec3(0.1 * w * std::cos(w * t), -0.05 * w * std::sin(w * t), 0.04 * t); }
Vec3 acceleration(double t) {
    return Vec3(-0.1 * w * w * std::sin(w * t), -0.05 * w * w * std::cos(w * t), 0.04);
}
double roll(double t) { return 0.1 * std::sin(w * t); }
double pitch(double t) { return 0.05 * std::sin(0.6 * w * t); }
double yaw(double t) { return 0.2 * t; }

std::filesystem::path write_table(double h, double duration) {
    const auto file = std::filesystem::temp_directory_path() / ("cargodyn-table-" + std::to_string(::getpid()) + ".csv");
    std::ofstream out(file);
    out.precision(17);
    out << "time [s],x [m],y [m],z [m],roll [rad],pitch [rad],yaw [rad]\n";
    for (int k = 0; k * h <= duration + 1e-12; ++k) {
        const double t = k * h;
        const Vec3 p = position(t);
        out << t << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << roll(t) << ',' << pitch(t) << ','
            << yaw(t) << '\n';
    }
    return file;
}

TEST(TableMotion, ReproducesTheMotionItWasSampledFrom) {
    const auto file = write_table(5e-3, 2.0);
    const auto table = make_table_motion(file);
    std::filesystem::remove(file);
    double worst_x = 0, worst_v = 0, worst_a = 0;
    for (double t = 0.2013; t < 1.8; t += 0.0731) {  // between the rows
        const TankMotion m = table->at(t);
        worst_x = std::max(worst_x, (m.position - position(t)).norm());
        worst_v = std::max(worst_v, (m.velocity - velocity(t)).norm());
        worst_a = std::max(worst_a, (m.acceleration - acceleration(t)).norm());
        EXPECT_LT((m.rotation_tank_to_world - cardan_rotation(roll(t), pitch(t), yaw(t))).norm(), 1e-5) << t;
    }
    std::printf("table motion, h = 5 ms: position %.2g m, velocity %.2g m/s, acceleration %.2g m/s^2\n",
                worst_x, worst_v, worst_a);
    EXPECT_LT(worst_x, 2e-8);
    EXPECT_LT(worst_v, 3e-5);
    EXPECT_LT(worst_a, 0.04);
}

TEST(TableMotion, VelocityIsTheDerivativeOfPositionAndSpinOfOrientation) {
    const auto file = write_table(5e-3, 2.0);
    const auto table = make_table_motion(file);
    std::filesystem::remove(file);
    const double d = 1e-6;
    for (double t = 0.2013; t < 1.8; t += 0.0731) {
        const TankMotion m = table->at(t), after = table->at(t + d), before = table->at(t - d);
        // the interpolant's own derivative: round-off of the difference quotient only
        EXPECT_LT((m.velocity - (after.position - before.position) / (2 * d)).norm(), 1e-6) << t;
        // dR/dt R^T = [omega]x
        const Mat3 spin = (after.rotation_tank_to_world - before.rotation_tank_to_world) / (2 * d) *
                          m.rotation_tank_to_world.transpose();
        const Vec3 omega(spin(2, 1), spin(0, 2), spin(1, 0));
        EXPECT_LT((m.angular_velocity - omega).norm(), 1e-6) << t;
    }
}

TEST(TableMotion, PositiveRollLowersTheRightSide) {
    const Mat3 r = cardan_rotation(0.1, 0.0, 0.0);
    EXPECT_GT((r * Vec3::UnitY()).z(), 0.0);   // the left side (y > 0) rises
    EXPECT_LT((r * -Vec3::UnitY()).z(), 0.0);  // the right side (y < 0) lowers
    // yaw turns x towards y (to the left), pitch > 0 lowers the front (x > 0)
    EXPECT_GT((cardan_rotation(0.0, 0.0, 0.1) * Vec3::UnitX()).y(), 0.0);
    EXPECT_LT((cardan_rotation(0.0, 0.1, 0.0) * Vec3::UnitX()).z(), 0.0);
}

}  // namespace
}  // namespace cargodyn::cargo
