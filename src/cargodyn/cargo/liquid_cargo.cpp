#include "cargodyn/cargo/liquid_cargo.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <utility>

namespace cargodyn::cargo {

LiquidCargo::LiquidCargo(geometry::TriangleMesh tank, LiquidFill fill, sph::SphConfig config,
                         Vec3 gravity_world)
    : tank_(std::move(tank)),
      set_(std::move(fill.particles)),
      fluid_(std::move(fill.fluid)),
      surface_height_(std::move(fill.surface_height)),
      sph_(config, tank_),
      gravity_world_(gravity_world) {}

void LiquidCargo::resume(sph::StepMemory memory, double damping_rate) {
    if (memory.acceleration.empty()) return;  // saved before the first step: prime as usual
    sph_.resume(set_, fluid_, std::move(memory));
    primed_ = true;
    primed_damping_ = damping_rate;
}

Wrench LiquidCargo::advance(double t_end, const MotionFunction& motion, double damping_rate,
                            Wrench* mean_world) {
    const auto loads = [&](double t) { return make_frame_loads(motion(t), gravity_world_); };
    if (!primed_ || damping_rate != primed_damping_) {
        sph_.prime(set_, fluid_, loads(time_), damping_rate);
        primed_ = true;
        primed_damping_ = damping_rate;
    }
    const double start = time_;
    const double span = t_end - start;
    if (span <= 0.0) {
        if (mean_world) *mean_world = rotate(motion(time_).rotation_tank_to_world, sph_.wall_wrench());
        return sph_.wall_wrench();
    }

    Wrench sum, sum_world;
    bool last = false;
    while (!last) {
        const double remaining = t_end - time_;
        double dt = sph_.stable_time_step();
        if (max_dt_ > 0.0) dt = std::min(dt, max_dt_);
        if (dt >= remaining * (1.0 - 1e-9)) {
            dt = remaining;
            last = true;
        } else if (dt > 0.5 * remaining) {
            dt = 0.5 * remaining;  // two equal steps rather than one and a sliver
        }
        const double t_next = last ? t_end : time_ + dt;
        const TankMotion mid = motion(time_ + 0.5 * dt);
        sph_.step(set_, fluid_, make_frame_loads(mid, gravity_world_), loads(t_next), dt,
                  damping_rate);
        const Wrench& w = sph_.step_wall_wrench();
        sum.force += dt * w.force;
        sum.torque += dt * w.torque;
        if (mean_world) {
            const Wrench world = rotate(mid.rotation_tank_to_world, w);
            sum_world.force += dt * world.force;
            sum_world.torque += dt * world.torque;
        }
        time_ = t_next;
        last_dt_ = dt;
        ++steps_;
    }
    if (mean_world) *mean_world = {sum_world.force / span, sum_world.torque / span};
    return {sum.force / span, sum.torque / span};
}

SettlingResult settle(LiquidCargo& cargo, const SettlingParams& params,
                      const std::function<void(double)>& on_sample) {
    const auto at_rest = [](double) { return TankMotion{}; };
    const auto box = geometry::bounding_box(cargo.tank());
    const double scale = particles::total_mass(cargo.particles()) * cargo.gravity_world().norm() *
                         (box.max.z() - box.min.z());

    // the centre of gravity at every sample of the last second, to see whether it still creeps
    const double height = box.max.z() - box.min.z();
    const auto samples_per_second = static_cast<std::size_t>(std::lround(1.0 / params.sample_interval));
    std::deque<Vec3> centres{particles::centre_of_mass(cargo.particles())};

    SettlingResult result;
    double previous = particles::kinetic_energy(cargo.particles());
    const double start = cargo.time();
    while (cargo.time() - start < params.max_time) {
        cargo.advance(cargo.time() + params.sample_interval, at_rest, params.damping_rate);
        const double energy = particles::kinetic_energy(cargo.particles());
        result.energy_rate = std::abs(energy - previous) / params.sample_interval / scale;
        previous = energy;
        centres.push_back(particles::centre_of_mass(cargo.particles()));
        if (centres.size() > samples_per_second + 1) centres.pop_front();
        const bool a_second = centres.size() == samples_per_second + 1;
        result.drift = a_second ? (centres.back() - centres.front()).norm() / height : 1.0;
        result.time = cargo.time() - start;
        if (on_sample) on_sample(result.time);
        if (result.time >= params.min_time && result.energy_rate < params.energy_rate_threshold &&
            result.drift < params.drift_threshold) {
            result.converged = true;
            break;
        }
    }
    result.kinetic_energy = previous;
    cargo.set_time(0.0);
    return result;
}

}  // namespace cargodyn::cargo
