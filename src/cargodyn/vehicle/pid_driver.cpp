// PID preview driver and PI speed hold (see pid_driver.hpp).

#include "cargodyn/vehicle/pid_driver.hpp"

#include <algorithm>
#include <cmath>

namespace cargodyn::vehicle {

PidDriver::PidDriver(const DriverParameters& p, const ReferencePath& path, double target_speed)
    : p_(p), path_(&path), target_speed_(target_speed), speed_hold_(p.speed_hold) {}

void PidDriver::advance(double dt, const Vec3& front_axle, double yaw, double speed) {
    // lateral deviation of the preview point from the path
    const double x = front_axle.x() + p_.preview_distance * std::cos(yaw);
    const double y = front_axle.y() + p_.preview_distance * std::sin(yaw);
    deviation_ = path_->lateral_position(x) - y;
    const double rate = first_ ? 0.0 : (deviation_ - previous_deviation_) / dt;
    previous_deviation_ = deviation_;
    first_ = false;

    // PID command and the first-order actuator (exact for the held command)
    deviation_integral_ += deviation_ * dt;
    const double command =
        std::clamp(p_.proportional_gain * deviation_ + p_.integral_gain * deviation_integral_ +
                       p_.derivative_gain * rate,
                   -p_.max_steering_angle, p_.max_steering_angle);
    actuator_angle_ += (command - actuator_angle_) * (1.0 - std::exp(-dt / p_.actuator_time_constant));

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
