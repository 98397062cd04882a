// PID preview driver and PI speed hold (see pid_driver.hpp).

#include "cargodyn/vehicle/pid_driver.hpp"

#include "cargodyn/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace cargodyn::vehicle {

PidDriver::PidDriver(const DriverParameters& p, const ReferencePath& path, double target_speed,
                     double wheelbase)
    : p_(p),
      path_(&path),
      target_speed_(target_speed),
      wheelbase_(wheelbase),
      speed_hold_(p.speed_hold) {
    if (p.curvature_feedforward && !(wheelbase > 0.0))
        throw ScenarioError("driver.curvature_feedforward needs the wheelbase (> 0) [m], found " +
                            std::to_string(wheelbase));
}

void PidDriver::advance(double dt, const Vec3& front_axle, double yaw, double speed) {
    // lateral deviation of the preview point from the path
    const Vec3 preview(front_axle.x() + p_.preview_distance * std::cos(yaw),
                       front_axle.y() + p_.preview_distance * std::sin(yaw), 0.0);
    deviation_ = path_->deviation(preview);
    const double rate = first_ ? 0.0 : (deviation_ - previous_deviation_) / dt;
    previous_deviation_ = deviation_;
    first_ = false;

    // PID command plus the kinematic feed-forward of the curvature ahead, within the limit
    const double integral = deviation_integral_ + deviation_ * dt;
    double command = p_.proportional_gain * deviation_ + p_.integral_gain * integral +
                     p_.derivative_gain * rate;
    feedforward_ = 0.0;
    if (p_.curvature_feedforward) {
        feedforward_ = std::atan(wheelbase_ * path_->curvature_at(preview));
        command += feedforward_;
    }
    const double limited = std::clamp(command, -p_.max_steering_angle, p_.max_steering_angle);
    saturated_ = limited != command;

    // conditional integration (anti-windup): at the limit, the integral does not grow further
    // into it; it may still shrink
    if (!saturated_ || (deviation_ > 0.0) != (command > 0.0)) deviation_integral_ = integral;

    // first-order actuator (exact for the held command)
    actuator_angle_ +=
        (limited - actuator_angle_) * (1.0 - std::exp(-dt / p_.actuator_time_constant));

    // PI speed hold on the rear drive torque, no braking by the engine
    if (!speed_hold_) {
        drive_torque_ = 0.0;
        return;
    }
    const double error = target_speed_ - speed;
    speed_error_integral_ += error * dt;
    drive_torque_ = std::clamp(p_.speed_gain * error + p_.speed_integral_gain * speed_error_integral_,
                               0.0, p_.max_drive_torque);
}

}  // namespace cargodyn::vehicle
