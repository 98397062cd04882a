#include "cargodyn/cosim/rigid_cargo.hpp"

namespace cargodyn::cosim {

Wrench rigid_cargo_wrench(const CargoProperties& cargo, const TankMotion& m,
                          const Vec3& gravity_world) {
    const Mat3& r = m.rotation_tank_to_world;
    const Vec3 arm = r * cargo.centre_of_gravity;
    const Mat3 inertia = r * cargo.inertia * r.transpose();
    const Vec3& w = m.angular_velocity;
    const Vec3 a_cog = m.acceleration + m.angular_acceleration.cross(arm) + w.cross(w.cross(arm));
    Wrench out;
    out.force = cargo.mass * (gravity_world - a_cog);
    out.torque = arm.cross(out.force) - (inertia * m.angular_acceleration + w.cross(inertia * w));
    return out;
}

Wrench mean_rigid_cargo_wrench(const CargoProperties& cargo, const TankMotionInterval& iv,
                               const Vec3& gravity_world) {
    const double mid = 0.5 * (iv.t_begin + iv.t_end);
    const Wrench a = rigid_cargo_wrench(cargo, iv.begin, gravity_world);
    const Wrench b = rigid_cargo_wrench(cargo, interpolate(iv, mid), gravity_world);
    const Wrench c = rigid_cargo_wrench(cargo, iv.end, gravity_world);
    return {(a.force + 4.0 * b.force + c.force) / 6.0, (a.torque + 4.0 * b.torque + c.torque) / 6.0};
}

}  // namespace cargodyn::cosim
