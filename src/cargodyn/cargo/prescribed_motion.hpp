// Tank motions prescribed before any vehicle exists: rest, constant acceleration (braking), sine
// oscillation, sinusoidal roll about an axis, and a time table read from CSV.
#pragma once

#include "cargodyn/core/rigid_motion.hpp"

#include <filesystem>
#include <memory>
#include <vector>

namespace cargodyn::cargo {

/// A tank motion as a function of time.
class PrescribedMotion {
public:
    virtual ~PrescribedMotion() = default;
    /// Pose, velocity and acceleration of the tank frame at time t [s].
    virtual TankMotion at(double t) const = 0;
};

std::unique_ptr<PrescribedMotion> make_rest_motion();
/// Acceleration `a` [m/s^2, world], reached linearly over `ramp_time` [s], from velocity v0.
std::unique_ptr<PrescribedMotion> make_constant_acceleration(const Vec3& a, double ramp_time,
                                                             const Vec3& v0);
/// Translation amplitude * sin(2 pi f t) [m, world].
std::unique_ptr<PrescribedMotion> make_sine_motion(const Vec3& amplitude, double frequency);
/// Roll angle amplitude * sin(2 pi f t) [rad] about the tank's x axis through `axis_point`
/// (tank frame) [m].
std::unique_ptr<PrescribedMotion> make_roll_sine(double amplitude, double frequency,
                                                 const Vec3& axis_point);
/// Time table: columns t [s], x, y, z [m], roll, pitch, yaw [rad] (Cardan x-y-z); monotone t.
/// Interpolated by cubic Hermite splines; velocities and accelerations are their derivatives.
std::unique_ptr<PrescribedMotion> make_table_motion(const std::filesystem::path& csv);

/// Rotation from Cardan angles (roll about x, then pitch about y, then yaw about z; R = Rz Ry Rx).
Mat3 cardan_rotation(double roll, double pitch, double yaw);

}  // namespace cargodyn::cargo
