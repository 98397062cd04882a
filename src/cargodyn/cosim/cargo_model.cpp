#include "cargodyn/cosim/cargo_model.hpp"

namespace cargodyn::cosim {

TankMotion interpolate(const TankMotionInterval& iv, double t) {
    const double h = iv.t_end - iv.t_begin;
    if (h <= 0.0) return iv.end;
    const double s = t - iv.t_begin;
    const TankMotion& a = iv.begin;
    const Vec3 jerk = (iv.end.acceleration - a.acceleration) / h;
    const Vec3 angular_jerk = (iv.end.angular_acceleration - a.angular_acceleration) / h;
    TankMotion m;
    m.acceleration = a.acceleration + jerk * s;
    m.velocity = a.velocity + a.acceleration * s + jerk * (0.5 * s * s);
    m.position = a.position + a.velocity * s + a.acceleration * (0.5 * s * s) + jerk * (s * s * s / 6.0);
    m.angular_acceleration = a.angular_acceleration + angular_jerk * s;
    m.angular_velocity = a.angular_velocity + a.angular_acceleration * s + angular_jerk * (0.5 * s * s);
    // rotation vector of the increment: integral of the angular velocity over [0, s]
    const Vec3 turn = a.angular_velocity * s + a.angular_acceleration * (0.5 * s * s) +
                      angular_jerk * (s * s * s / 6.0);
    const double angle = turn.norm();
    const Mat3 increment = angle > 0.0 ? Eigen::AngleAxisd(angle, turn / angle).toRotationMatrix()
                                       : Mat3::Identity();
    m.rotation_tank_to_world = increment * a.rotation_tank_to_world;
    // land on the end pose exactly (the vehicle's pose is the truth at exchange points)
    if (t >= iv.t_end) m = iv.end;
    return m;
}

}  // namespace cargodyn::cosim
