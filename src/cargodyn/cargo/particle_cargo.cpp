#include "cargodyn/cargo/particle_cargo.hpp"

#include <cmath>

namespace cargodyn::cargo {

ParticleCargo::ParticleCargo(geometry::TriangleMesh tank, particles::ParticleSet set,
                             dem::DemConfig config, double dt, Vec3 gravity_world)
    : tank_(std::move(tank)),
      set_(std::move(set)),
      dem_(config, tank_, set_),
      dt_(dt),
      gravity_world_(gravity_world) {}

Wrench ParticleCargo::advance(double t_end, const MotionFunction& motion, double damping_rate,
                              Wrench* mean_world) {
    const double span = t_end - time_;
    if (!primed_) {
        dem_.prime(set_, make_frame_loads(motion(time_), gravity_world_), damping_rate);
        primed_ = true;
    }
    if (span <= 0.0) {
        if (mean_world) *mean_world = rotate(motion(time_).rotation_tank_to_world, dem_.wall_wrench());
        return dem_.wall_wrench();
    }
    // equal steps that land on t_end exactly, none longer than dt
    const auto n = static_cast<std::size_t>(std::ceil(span / dt_ * (1.0 - 1e-12)));
    const double h = span / static_cast<double>(n);
    const double start = time_;
    Wrench sum, sum_world;
    for (std::size_t k = 1; k <= n; ++k) {
        const double t = k == n ? t_end : start + static_cast<double>(k) * h;
        const TankMotion m = motion(t);
        const FrameLoads loads = make_frame_loads(m, gravity_world_);
        if (reference_)
            reference_->step(dem_, set_, loads, h, damping_rate);
        else
            dem_.step(set_, loads, h, damping_rate);
        time_ = t;
        ++steps_;
        sum += dem_.wall_wrench();
        if (mean_world) sum_world += rotate(m.rotation_tank_to_world, dem_.wall_wrench());
    }
    const double inv = 1.0 / static_cast<double>(n);
    if (mean_world) *mean_world = {sum_world.force * inv, sum_world.torque * inv};
    return {sum.force * inv, sum.torque * inv};
}

void ParticleCargo::restore(double time, std::span<const Vec3> positions_at_build,
                            const std::vector<dem::PairHistoryEntry>& history) {
    dem_.restore(set_, positions_at_build, history);
    time_ = time;
    primed_ = true;
}

SettlingResult settle(ParticleCargo& cargo, const SettlingParams& params,
                      const std::function<void(double)>& on_sample) {
    const auto at_rest = [](double) { return TankMotion{}; };
    double zmin = 1e300, zmax = -1e300;
    for (const Vec3& p : cargo.tank().vertices) zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z());
    const double scale =
        particles::total_mass(cargo.particles()) * cargo.gravity_world().norm() * (zmax - zmin);

    SettlingResult result;
    double previous = particles::kinetic_energy(cargo.particles());
    const double start = cargo.time();
    double quiet_since = start;  // the rate has been below the threshold since then
    while (cargo.time() - start < params.max_time) {
        cargo.advance(cargo.time() + params.sample_interval, at_rest, params.damping_rate);
        const double energy = particles::kinetic_energy(cargo.particles());
        result.energy_rate = std::abs(energy - previous) / params.sample_interval / scale;
        previous = energy;
        result.time = cargo.time() - start;
        if (on_sample) on_sample(result.time);
        if (result.energy_rate >= params.energy_rate_threshold) quiet_since = cargo.time();
        const bool still = energy < params.energy_rate_threshold * params.window * scale;
        if (result.time >= params.min_time && still &&
            cargo.time() - quiet_since >= params.window * (1.0 - 1e-9)) {
            result.converged = true;
            break;
        }
    }
    result.kinetic_energy = previous;
    cargo.set_time(0.0);
    return result;
}

}  // namespace cargodyn::cargo
