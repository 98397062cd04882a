#include "cargodyn/cargo/rigid_cargo_model.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstring>

namespace cargodyn::cargo {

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

namespace {

Wrench simpson(const Wrench& a, const Wrench& b, const Wrench& c) {
    return {(a.force + 4.0 * b.force + c.force) / 6.0, (a.torque + 4.0 * b.torque + c.torque) / 6.0};
}

}  // namespace

Wrench mean_rigid_cargo_wrench(const CargoProperties& cargo, const TankMotionInterval& iv,
                               const Vec3& gravity_world) {
    const double mid = 0.5 * (iv.t_begin + iv.t_end);
    return simpson(rigid_cargo_wrench(cargo, iv.begin, gravity_world),
                   rigid_cargo_wrench(cargo, interpolate(iv, mid), gravity_world),
                   rigid_cargo_wrench(cargo, iv.end, gravity_world));
}

RigidCargoModel::RigidCargoModel(const CargoProperties& properties, geometry::TriangleMesh tank,
                                 Vec3 gravity_world)
    : properties_(properties), tank_(std::move(tank)), gravity_world_(gravity_world) {}

CargoWrench RigidCargoModel::advance_to(double t_end, const MotionFunction& motion) {
    const double times[3] = {time_, 0.5 * (time_ + t_end), t_end};
    Wrench world[3], tank[3];
    for (int k = 0; k < 3; ++k) {
        const TankMotion m = motion(times[k]);
        world[k] = rigid_cargo_wrench(properties_, m, gravity_world_);
        tank[k] = rotate(m.rotation_tank_to_world.transpose(), world[k]);
    }
    time_ = t_end;
    return {simpson(tank[0], tank[1], tank[2]), simpson(world[0], world[1], world[2])};
}

Wrench RigidCargoModel::advance(const TankMotionInterval& interval) {
    if (std::abs(interval.t_begin - time_) > 1e-9 * std::max(1.0, std::abs(interval.t_begin)))
        throw SimulationError(fmt::format(
            "co-simulation: the interval starts at t = {} s but the rigid cargo is at t = {} s",
            interval.t_begin, time_));
    time_ = interval.t_end;
    return mean_rigid_cargo_wrench(properties_, interval, gravity_world_);
}

std::vector<std::uint8_t> RigidCargoModel::save_state() const {
    std::vector<std::uint8_t> state(sizeof time_);
    std::memcpy(state.data(), &time_, sizeof time_);
    return state;
}

void RigidCargoModel::restore_state(std::span<const std::uint8_t> state) {
    if (state.size() != sizeof time_)
        throw SimulationError(fmt::format("rigid cargo: a saved state has {} bytes, expected {}",
                                          state.size(), sizeof time_));
    std::memcpy(&time_, state.data(), sizeof time_);
}

std::unique_ptr<CargoModel> RigidCargoModel::clone() const {
    return std::make_unique<RigidCargoModel>(*this);
}

std::string RigidCargoModel::label() const {
    return fmt::format("rigid cargo of {:.0f} kg", properties_.mass);
}

}  // namespace cargodyn::cargo
