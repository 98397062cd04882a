#include "cargodyn/fmu/variables.hpp"

#include <algorithm>
#include <array>

namespace cargodyn::fmu {
namespace {

using enum VariableType;
using enum Variability;
using Causality::independent, Causality::parameter, Causality::calculated_parameter;

constexpr Variable in(std::uint32_t ref, const char* name, const char* unit, double start,
                         const char* description) {
    return {ref, name, float64, Causality::input, continuous, unit, start, description};
}
constexpr Variable out(std::uint32_t ref, const char* name, const char* unit, const char* description) {
    return {ref, name, float64, Causality::output, continuous, unit, 0.0, description};
}
constexpr Variable calculated(std::uint32_t ref, const char* name, const char* unit, const char* description) {
    return {ref, name, float64, calculated_parameter, fixed, unit, 0.0, description};
}

constexpr std::array table{
    Variable{vr::time, "time", float64, independent, continuous, "s", 0.0, "simulation time"},
    in(1, "tank.position.x", "m", 0.0, "tank reference point, world"),
    in(2, "tank.position.y", "m", 0.0, "tank reference point, world"),
    in(3, "tank.position.z", "m", 0.0, "tank reference point, world"),
    in(4, "tank.orientation.w", "", 1.0, "unit quaternion, tank axes to world axes"),
    in(5, "tank.orientation.x", "", 0.0, "unit quaternion, tank axes to world axes"),
    in(6, "tank.orientation.y", "", 0.0, "unit quaternion, tank axes to world axes"),
    in(7, "tank.orientation.z", "", 0.0, "unit quaternion, tank axes to world axes"),
    in(8, "tank.velocity.x", "m/s", 0.0, "velocity of the reference point, world"),
    in(9, "tank.velocity.y", "m/s", 0.0, "velocity of the reference point, world"),
    in(10, "tank.velocity.z", "m/s", 0.0, "velocity of the reference point, world"),
    in(11, "tank.angular_velocity.x", "rad/s", 0.0, "angular velocity of the tank, world"),
    in(12, "tank.angular_velocity.y", "rad/s", 0.0, "angular velocity of the tank, world"),
    in(13, "tank.angular_velocity.z", "rad/s", 0.0, "angular velocity of the tank, world"),
    in(14, "tank.acceleration.x", "m/s2", 0.0, "acceleration of the reference point, world"),
    in(15, "tank.acceleration.y", "m/s2", 0.0, "acceleration of the reference point, world"),
    in(16, "tank.acceleration.z", "m/s2", 0.0, "acceleration of the reference point, world"),
    in(17, "tank.angular_acceleration.x", "rad/s2", 0.0, "angular acceleration of the tank, world"),
    in(18, "tank.angular_acceleration.y", "rad/s2", 0.0, "angular acceleration of the tank, world"),
    in(19, "tank.angular_acceleration.z", "rad/s2", 0.0, "angular acceleration of the tank, world"),
    out(20, "cargo.force.x", "N", "cargo on the tank, mean over the last step, world"),
    out(21, "cargo.force.y", "N", "cargo on the tank, mean over the last step, world"),
    out(22, "cargo.force.z", "N", "cargo on the tank, mean over the last step, world"),
    out(23, "cargo.torque.x", "N.m", "about the reference point, mean over the last step, world"),
    out(24, "cargo.torque.y", "N.m", "about the reference point, mean over the last step, world"),
    out(25, "cargo.torque.z", "N.m", "about the reference point, mean over the last step, world"),
    out(26, "rigid.force.x", "N", "equivalent rigid cargo under the same motion, world"),
    out(27, "rigid.force.y", "N", "equivalent rigid cargo under the same motion, world"),
    out(28, "rigid.force.z", "N", "equivalent rigid cargo under the same motion, world"),
    out(29, "rigid.torque.x", "N.m", "equivalent rigid cargo, about the reference point, world"),
    out(30, "rigid.torque.y", "N.m", "equivalent rigid cargo, about the reference point, world"),
    out(31, "rigid.torque.z", "N.m", "equivalent rigid cargo, about the reference point, world"),
    out(32, "cargo.centre_of_gravity_tank.x", "m", "centre of gravity now, tank frame"),
    out(33, "cargo.centre_of_gravity_tank.y", "m", "centre of gravity now, tank frame"),
    out(34, "cargo.centre_of_gravity_tank.z", "m", "centre of gravity now, tank frame"),
    out(35, "cargo.kinetic_energy", "J", "kinetic energy relative to the tank"),
    Variable{vr::threads, "threads", int32, parameter, fixed, "", 1.0,
             "OpenMP threads of the cargo's step (the caller's thread count is restored after each call)"},
    Variable{vr::inputs_at_step_end, "inputs_at_step_end", boolean, parameter, fixed, "", 0.0,
             "false: the inputs are the motion at the start of each step, accelerations held over it; "
             "true: at its end (the vehicle stepped first), interpolated from the previous inputs"},
    calculated(110, "exchange_interval", "s", "the internal step of one exchange interval; steps are multiples of it"),
    calculated(111, "cargo.mass", "kg", "settled cargo"),
    calculated(112, "cargo.inertia_tank.xx", "kg.m2", "settled cargo, about its centre of gravity, tank axes"),
    calculated(113, "cargo.inertia_tank.yy", "kg.m2", "settled cargo, about its centre of gravity, tank axes"),
    calculated(114, "cargo.inertia_tank.zz", "kg.m2", "settled cargo, about its centre of gravity, tank axes"),
    calculated(115, "cargo.inertia_tank.xy", "kg.m2", "settled cargo, about its centre of gravity, tank axes"),
    calculated(116, "cargo.inertia_tank.xz", "kg.m2", "settled cargo, about its centre of gravity, tank axes"),
    calculated(117, "cargo.inertia_tank.yz", "kg.m2", "settled cargo, about its centre of gravity, tank axes"),
    calculated(118, "cargo.settled_centre_of_gravity_tank.x", "m", "settled cargo, tank frame"),
    calculated(119, "cargo.settled_centre_of_gravity_tank.y", "m", "settled cargo, tank frame"),
    calculated(120, "cargo.settled_centre_of_gravity_tank.z", "m", "settled cargo, tank frame"),
    Variable{vr::particles, "cargo.particles", int32, calculated_parameter, fixed, "", 0.0,
             "particles of the cargo (its settled cargo's for a rigid one, 0 for a reduced one)"},
};

}  // namespace

std::span<const Variable> variables() { return table; }

const Variable* find_variable(std::uint32_t value_reference) {
    const auto it = std::lower_bound(table.begin(), table.end(), value_reference,
                                     [](const Variable& v, std::uint32_t r) { return v.value_reference < r; });
    return it != table.end() && it->value_reference == value_reference ? &*it : nullptr;
}

}  // namespace cargodyn::fmu
