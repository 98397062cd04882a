#include "cargodyn/cargo/reduced_cargo_model.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstring>

namespace cargodyn::cargo {

FrameLoads lerp(const FrameLoads& a, const FrameLoads& b, double s) {
    const double r = 1.0 - s;
    return {r * a.gravity_tank + s * b.gravity_tank, r * a.acceleration_tank + s * b.acceleration_tank,
            r * a.angular_velocity_tank + s * b.angular_velocity_tank,
            r * a.angular_acceleration_tank + s * b.angular_acceleration_tank};
}

namespace {
/// The twin's mass properties as the reduced model reports them: it has no particles.
CargoProperties without_particles(CargoProperties p) {
    p.particles = 0;
    return p;
}
}  // namespace

ReducedCargoModel::ReducedCargoModel(const CargoProperties& twin, geometry::TriangleMesh tank,
                                     double max_step, Vec3 gravity_world)
    : rigid_(without_particles(twin), std::move(tank), gravity_world), max_step_(max_step),
      gravity_world_(gravity_world) {
    if (!(max_step > 0.0))
        throw SimulationError(fmt::format("reduced cargo: the sub-step must be positive, got {} s", max_step));
}

CargoWrench ReducedCargoModel::advance_elements(double t_end, const MotionFunction& motion) {
    const double t0 = time();
    const double span = t_end - t0;
    CargoWrench mean;
    if (!(span > 0.0)) return mean;
    const int n = std::max(1, static_cast<int>(std::ceil(span / max_step_ - 1e-9)));
    const double h = span / n;
    TankMotion m = motion(t0);
    FrameLoads loads = make_frame_loads(m, gravity_world_);
    auto add = [&](double weight) {
        const Wrench tank = extra_wrench(loads);
        const Wrench world = rotate(m.rotation_tank_to_world, tank);
        mean.tank.force += weight * tank.force, mean.tank.torque += weight * tank.torque;
        mean.world.force += weight * world.force, mean.world.torque += weight * world.torque;
    };
    add(0.5 / n);
    for (int k = 1; k <= n; ++k) {
        const TankMotion next = motion(k == n ? t_end : t0 + k * h);
        const FrameLoads next_loads = make_frame_loads(next, gravity_world_);
        step(h, loads, next_loads);
        m = next, loads = next_loads;
        add((k == n ? 0.5 : 1.0) / n);
    }
    steps_ += static_cast<std::size_t>(n);
    for (const Vec3* v : {&mean.world.force, &mean.world.torque, &mean.tank.force, &mean.tank.torque})
        if (!v->allFinite())
            throw SimulationError(fmt::format("reduced cargo: the wrench is not finite at t = {} s", t_end));
    return mean;
}

CargoWrench ReducedCargoModel::advance_to(double t_end, const MotionFunction& motion) {
    const CargoWrench extra = advance_elements(t_end, motion);
    CargoWrench w = rigid_.advance_to(t_end, motion);
    w.tank += extra.tank;
    w.world += extra.world;
    return w;
}

Wrench ReducedCargoModel::advance(const TankMotionInterval& interval) {
    if (std::abs(interval.t_begin - time()) > 1e-9 * std::max(1.0, std::abs(interval.t_begin)))
        throw SimulationError(fmt::format(
            "co-simulation: the interval starts at t = {} s but the reduced cargo is at t = {} s",
            interval.t_begin, time()));
    const CargoWrench extra =
        advance_elements(interval.t_end, [&](double t) { return interpolate(interval, t); });
    Wrench w = rigid_.advance(interval);
    w += extra.world;
    return w;
}

std::vector<std::uint8_t> ReducedCargoModel::save_state() const {
    const std::vector<double> elements = element_state();
    const std::vector<std::uint8_t> clock = rigid_.save_state();
    std::vector<std::uint8_t> out(clock);
    out.resize(clock.size() + elements.size() * sizeof(double));
    std::memcpy(out.data() + clock.size(), elements.data(), elements.size() * sizeof(double));
    return out;
}

void ReducedCargoModel::restore_state(std::span<const std::uint8_t> state) {
    const std::size_t clock = sizeof(double);
    const std::size_t expected = clock + element_state().size() * sizeof(double);
    if (state.size() != expected)
        throw SimulationError(fmt::format("reduced cargo: a saved state has {} bytes, expected {}",
                                          state.size(), expected));
    rigid_.restore_state(state.first(clock));
    std::vector<double> elements((state.size() - clock) / sizeof(double));
    std::memcpy(elements.data(), state.data() + clock, state.size() - clock);
    set_element_state(elements);
}

Vec3 ReducedCargoModel::centre_of_gravity() const {
    const CargoProperties p = rigid_.properties();
    return p.centre_of_gravity + moment_of_displacement() / p.mass;
}

void ReducedCargoModel::add_summary_tail(io::JsonValue& summary) const {
    io::JsonValue reduced = io::JsonValue::object();
    reduced["max_sub_step_s"] = max_step_;
    reduced["sub_steps"] = steps_;
    add_model_summary(reduced);
    summary["reduced"] = std::move(reduced);
}

}  // namespace cargodyn::cargo
