// PID preview driver: the deviation it steers on, the curvature feed-forward, the anti-windup of
// the deviation integral and the speed hold's target.
// Reference: the driver as it was before the path could be a circle (copied below as the
// oracle), the Ackermann angle atan(L / R) of a kinematic vehicle on a circle of radius R, and
// the speed hold's law torque = speed_gain (target - speed) without its integral.

#include "cargodyn/vehicle/pid_driver.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/vehicle/reference_path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace cargodyn::vehicle {
namespace {

/// The steering and speed law of PidDriver before deviation() and the feed-forward, for y(x)
/// paths: the oracle that the existing runs do not change by a bit.
struct DriverBeforeCircles {
    DriverParameters p;
    const ReferencePath* path;
    double target_speed;
    double deviation_integral = 0.0, actuator_angle = 0.0, speed_error_integral = 0.0;
    double drive_torque = 0.0, deviation = 0.0, previous_deviation = 0.0;
    bool first = true;

    void advance(double dt, const Vec3& front_axle, double yaw, double speed) {
        const double x = front_axle.x() + p.preview_distance * std::cos(yaw);
        const double y = front_axle.y() + p.preview_distance * std::sin(yaw);
        deviation = path->lateral_position(x) - y;
        const double rate = first ? 0.0 : (deviation - previous_deviation) / dt;
        previous_deviation = deviation;
        first = false;
        deviation_integral += deviation * dt;
        const double command =
            std::clamp(p.proportional_gain * deviation + p.integral_gain * deviation_integral +
                           p.derivative_gain * rate,
                       -p.max_steering_angle, p.max_steering_angle);
        actuator_angle +=
            (command - actuator_angle) * (1.0 - std::exp(-dt / p.actuator_time_constant));
        const double error = target_speed - speed;
        speed_error_integral += error * dt;
        drive_torque =
            std::clamp(p.speed_gain * error + p.speed_integral_gain * speed_error_integral, 0.0,
                       p.max_drive_torque);
    }
};

/// A front axle weaving across the lane change at 15 m/s, far enough off the path at times to
/// saturate the steering (gains raised for that).
struct WeavingPose {
    Vec3 front_axle;
    double yaw;
    double speed;
};

std::vector<WeavingPose> weaving_poses() {
    std::vector<WeavingPose> poses;
    for (int k = 0; k < 20000; ++k) {
        const double t = 5e-4 * k;
        poses.push_back({Vec3(15.0 * t, 2.5 * std::sin(0.9 * t), 0.0), 0.3 * std::cos(1.3 * t),
                         15.0 + 0.5 * std::sin(0.4 * t)});
    }
    return poses;
}

TEST(PidDriver, MatchesTheDriverBeforeCirclesBitForBitOnYOfXPaths) {
    const ReferencePath path = ReferencePath::iso3888_1(2.5, 20.0);
    DriverParameters defaults;
    DriverParameters saturating;  // the default integral gain 0, the limit reached often
    saturating.proportional_gain = 0.4;
    saturating.max_steering_angle = 0.3;
    DriverParameters integrating;  // integral on, steering never at its limit
    integrating.integral_gain = 0.01;
    integrating.max_steering_angle = 10.0;
    for (const DriverParameters* run : {&defaults, &saturating, &integrating}) {
        const DriverParameters& p = *run;
        PidDriver driver(p, path, 15.0);
        DriverBeforeCircles oracle{p, &path, 15.0};
        bool saturated_once = false;
        for (const WeavingPose& pose : weaving_poses()) {
            driver.advance(5e-4, pose.front_axle, pose.yaw, pose.speed);
            oracle.advance(5e-4, pose.front_axle, pose.yaw, pose.speed);
            ASSERT_EQ(driver.preview_deviation(), oracle.deviation);
            ASSERT_EQ(driver.steering_angle(), oracle.actuator_angle);
            ASSERT_EQ(driver.drive_torque(), oracle.drive_torque);
            saturated_once = saturated_once || driver.steering_saturated();
        }
        // the oracle winds its integral up: only unsaturated runs may use an integral gain
        if (run == &saturating) {
            EXPECT_TRUE(saturated_once);
        }
        if (run == &integrating) {
            EXPECT_FALSE(saturated_once);
        }
    }
}

TEST(PidDriver, SteersOnTheCircleDeviationOfThePreviewPoint) {
    // on the circle's start heading +x, the preview point 12 m ahead lies outside the circle by
    // sqrt(100^2 + 12^2) - 100 (the path is to its left)
    const Vec3 start(0.0, -100.0, 0.0);
    const ReferencePath circle = ReferencePath::circle(start, 100.0);
    DriverParameters p;
    PidDriver driver(p, circle, 10.0);
    driver.advance(1e-3, start, 0.0, 10.0);
    EXPECT_DOUBLE_EQ(driver.preview_deviation(), std::hypot(100.0, 12.0) - 100.0);
    EXPECT_GT(driver.steering_angle(), 0.0);  // outside: steer left, towards the centre
    // inside the circle by 2 m at the preview point: steer right
    PidDriver inside(p, circle, 10.0);
    inside.advance(1e-3, Vec3(-12.0, -98.0, 0.0), 0.0, 10.0);
    EXPECT_NEAR(inside.preview_deviation(), -2.0, 1e-12);
    EXPECT_LT(inside.steering_angle(), 0.0);
}

TEST(PidDriver, FeedForwardIsTheAckermannAngleOnTheCircle) {
    // the preview point on the circle (deviation 0 to round-off), heading tangent there: the
    // command is atan(L / R) alone, and the actuator settles on it
    const double radius = 100.0, wheelbase = 4.8, angle = 0.7;
    const ReferencePath circle = ReferencePath::circle(Vec3(0.0, 0.0, 0.0), radius);
    const Vec3 centre = circle.circle_geometry()->centre;
    DriverParameters p;
    p.curvature_feedforward = true;
    p.integral_gain = 0.05;
    const Vec3 preview = centre + radius * Vec3(std::sin(angle), -std::cos(angle), 0.0);
    const Vec3 front_axle =
        preview - p.preview_distance * Vec3(std::cos(angle), std::sin(angle), 0.0);
    PidDriver driver(p, circle, 10.0, wheelbase);
    for (int k = 0; k < 4000; ++k) driver.advance(5e-4, front_axle, angle, 10.0);  // 20 tau
    EXPECT_NEAR(driver.preview_deviation(), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(driver.steering_feedforward(), std::atan(wheelbase / radius));
    EXPECT_NEAR(driver.steering_angle(), std::atan(wheelbase / radius), 1e-9);

    // without the flag: no feed-forward, the same pose gives no steering
    DriverParameters plain = p;
    plain.curvature_feedforward = false;
    PidDriver without(plain, circle, 10.0, wheelbase);
    for (int k = 0; k < 4000; ++k) without.advance(5e-4, front_axle, angle, 10.0);
    EXPECT_EQ(without.steering_feedforward(), 0.0);
    EXPECT_NEAR(without.steering_angle(), 0.0, 1e-12);
}

TEST(PidDriver, KinematicTruckSettlesOnTheCircleWithThePreviewPointOnIt) {
    // closed loop with a kinematic single-track truck (rear axle along the heading, yaw rate
    // v tan(delta) / L), from the circle's start: with the integral the preview point settles
    // on the circle, so the rear axle runs on sqrt(R^2 - (L + d)^2) and the front axle on
    // sqrt(R^2 - (L + d)^2 + L^2), 1.3 m inside R: the preview geometry, not a tracking error.
    // Tolerances: explicit Euler at dt = 5e-4 s puts the axles 4e-4 m off (measured)
    const double radius = 100.0, wheelbase = 4.8, speed = 10.0, dt = 5e-4;
    const ReferencePath circle = ReferencePath::circle(Vec3(0.0, 0.0, 0.0), radius);
    const Vec3 centre = circle.circle_geometry()->centre;
    DriverParameters p;
    p.curvature_feedforward = true;
    p.integral_gain = 0.02;
    PidDriver driver(p, circle, speed, wheelbase);
    Vec3 rear(-wheelbase, 0.0, 0.0);
    double yaw = 0.0;
    for (int k = 0; k < 240000; ++k) {  // 120 s, about two laps
        const Vec3 front = rear + wheelbase * Vec3(std::cos(yaw), std::sin(yaw), 0.0);
        driver.advance(dt, front, yaw, speed);
        rear += speed * dt * Vec3(std::cos(yaw), std::sin(yaw), 0.0);
        yaw += speed * std::tan(driver.steering_angle()) / wheelbase * dt;
    }
    const Vec3 front = rear + wheelbase * Vec3(std::cos(yaw), std::sin(yaw), 0.0);
    const double reach = wheelbase + p.preview_distance;
    const double rear_radius = std::sqrt(radius * radius - reach * reach);
    EXPECT_NEAR(driver.preview_deviation(), 0.0, 1e-6);
    EXPECT_NEAR((rear - centre).norm(), rear_radius, 5e-3);
    EXPECT_NEAR((front - centre).norm(), std::hypot(rear_radius, wheelbase), 5e-3);
    EXPECT_NEAR(driver.steering_angle(), std::atan(wheelbase / rear_radius), 1e-5);
    EXPECT_FALSE(driver.steering_saturated());
}

TEST(PidDriver, FeedForwardNeedsTheWheelbase) {
    const ReferencePath circle = ReferencePath::circle(Vec3(0.0, 0.0, 0.0), 100.0);
    DriverParameters p;
    p.curvature_feedforward = true;
    EXPECT_THROW(PidDriver(p, circle, 10.0), ScenarioError);
    EXPECT_NO_THROW(PidDriver(p, circle, 10.0, 4.8));
}

TEST(PidDriver, DeviationIntegralDoesNotWindUpAtTheSteeringLimit) {
    // 10 m to the right of a straight path for 2 s: P alone asks 1 rad, cut to 0.5. A wound-up
    // integral would reach 20 m s (1 rad at integral_gain 0.05) and hold the steering at the left
    // limit long after the deviation changes sign; held, it lets the command follow at once
    const ReferencePath straight = ReferencePath::straight(1000.0);
    DriverParameters p;
    p.integral_gain = 0.05;
    p.derivative_gain = 0.0;
    PidDriver driver(p, straight, 10.0);
    const double dt = 1e-3;
    for (int k = 0; k < 2000; ++k) driver.advance(dt, Vec3(10.0 * k * dt, -10.0, 0.0), 0.0, 10.0);
    EXPECT_TRUE(driver.steering_saturated());
    EXPECT_NEAR(driver.steering_angle(), p.max_steering_angle, 1e-6);

    // now 1 m to the left for 0.5 s: the command is -0.1 rad (P) plus 0.05 * -0.5 (I), the
    // actuator 0.005 rad behind it; wound up, it would still be at +0.5
    for (int k = 0; k < 500; ++k)
        driver.advance(dt, Vec3(20.0 + 10.0 * k * dt, 1.0, 0.0), 0.0, 10.0);
    EXPECT_FALSE(driver.steering_saturated());
    EXPECT_NEAR(driver.steering_angle(), -0.125, 0.01);
}

TEST(PidDriver, SetTargetSpeedChangesTheSpeedHoldError) {
    // without the speed integral the torque is speed_gain (target - speed)
    const ReferencePath straight = ReferencePath::straight(1000.0);
    DriverParameters p;
    p.speed_gain = 1000.0;
    p.speed_integral_gain = 0.0;
    PidDriver driver(p, straight, 10.0);
    driver.advance(1e-3, Vec3(0.0, 0.0, 0.0), 0.0, 8.0);
    EXPECT_DOUBLE_EQ(driver.drive_torque(), 2000.0);
    driver.set_target_speed(12.0);
    EXPECT_EQ(driver.target_speed(), 12.0);
    driver.advance(1e-3, Vec3(0.01, 0.0, 0.0), 0.0, 8.0);
    EXPECT_DOUBLE_EQ(driver.drive_torque(), 4000.0);
    driver.set_target_speed(7.0);  // above the target: no torque (no engine braking)
    driver.advance(1e-3, Vec3(0.02, 0.0, 0.0), 0.0, 8.0);
    EXPECT_EQ(driver.drive_torque(), 0.0);
}

}  // namespace
}  // namespace cargodyn::vehicle
