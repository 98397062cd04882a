// Driver model: a PID controller on the lateral deviation of a preview point from the reference
// path, steering through a first-order actuator (the two driver states: deviation integral and
// actuator angle), with an optional kinematic feed-forward of the path's curvature, and a PI
// speed hold on the rear-wheel drive torque that can be switched off.
// Structure after Chrono's ChPathFollowerDriver (shared/reference/validation-data.md sec. 1.4);
// the feed-forward is the Ackermann road-wheel angle atan(L kappa) (Gillespie, Fundamentals of
// Vehicle Dynamics, eq. 6-1 without the understeer term, which the integral takes up).
#pragma once

#include "cargodyn/vehicle/reference_path.hpp"

namespace cargodyn::vehicle {

struct DriverParameters {
    double preview_distance = 12.0;        ///< preview point ahead of the front axle [m]
    double proportional_gain = 0.1;        ///< road-wheel angle per deviation [rad/m]
    double integral_gain = 0.0;            ///< [rad/(m s)]
    double derivative_gain = 0.02;         ///< [rad s/m]
    double actuator_time_constant = 0.1;   ///< first-order steering actuator lag [s]
    double max_steering_angle = 0.5;       ///< command limit [rad]
    bool speed_hold = true;                ///< false: no drive torque (coasting)
    double speed_gain = 4000.0;            ///< drive torque per wheel per speed error [N m s/m]
    double speed_integral_gain = 2000.0;   ///< [N m/m]
    double max_drive_torque = 10000.0;     ///< per driven wheel [N m]
    /// Add the kinematic road-wheel angle atan(wheelbase kappa) for the path's curvature at the
    /// preview point to the PID command (needs the wheelbase given to PidDriver).
    bool curvature_feedforward = false;
};

class PidDriver {
public:
    /// wheelbase [m]: needed (> 0) only with parameters.curvature_feedforward, otherwise unused;
    /// a feed-forward without one throws ScenarioError.
    PidDriver(const DriverParameters& parameters, const ReferencePath& path, double target_speed,
              double wheelbase = 0.0);

    /// Advance the driver states over dt [s] given the front-axle centre (world), the yaw angle
    /// [rad] and the forward speed [m/s].
    void advance(double dt, const Vec3& front_axle, double yaw, double speed);

    double steering_angle() const { return actuator_angle_; }  ///< actuator output [rad]
    double drive_torque() const { return drive_torque_; }      ///< per rear wheel [N m]
    /// Deviation of the preview point, ReferencePath::deviation: positive with the path to its
    /// left (y_path - y_preview for y(x) paths) [m].
    double preview_deviation() const { return deviation_; }
    /// Feed-forward part of the last steering command, atan(wheelbase kappa); 0 without [rad].
    double steering_feedforward() const { return feedforward_; }
    /// Whether the last steering command was cut to max_steering_angle (the deviation integral
    /// is then held rather than wound up further).
    bool steering_saturated() const { return saturated_; }
    double target_speed() const { return target_speed_; }  ///< [m/s]
    /// Hold this speed from the next advance on [m/s]; the speed hold keeps its integral.
    void set_target_speed(double speed) { target_speed_ = speed; }
    void set_speed_hold(bool on) { speed_hold_ = on; }
    /// Start the speed hold at this drive torque per driven wheel [N m], as if its integral had
    /// wound up to it (a feed-forward of the steady resistance, so that it does not lag).
    void preset_drive_torque(double torque) {
        if (p_.speed_integral_gain > 0.0) speed_error_integral_ = torque / p_.speed_integral_gain;
    }
    /// Follow another path from now on: the speed hold keeps its state, the path controller
    /// starts afresh (no deviation integral, no derivative from the old path); the steering
    /// actuator stays where it is.
    void follow(const ReferencePath& path) {
        path_ = &path;
        deviation_integral_ = 0.0;
        deviation_ = previous_deviation_ = 0.0;
        first_ = true;
    }

private:
    DriverParameters p_;
    const ReferencePath* path_;
    double target_speed_;
    double wheelbase_;  // [m]
    bool speed_hold_;
    // driver states
    double deviation_integral_ = 0.0;  // [m s]
    double actuator_angle_ = 0.0;      // [rad]
    // speed hold state and outputs
    double speed_error_integral_ = 0.0;
    double drive_torque_ = 0.0;
    double deviation_ = 0.0;
    double previous_deviation_ = 0.0;
    double feedforward_ = 0.0;  // [rad]
    bool saturated_ = false;
    bool first_ = true;
};

}  // namespace cargodyn::vehicle
