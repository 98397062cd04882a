#include "cargodyn/cosim/particle_cargo_model.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/io/checkpoint.hpp"

#include <fmt/core.h>

#include <cmath>
#include <sstream>

namespace cargodyn::cosim {

CargoProperties properties_of(const particles::ParticleSet& set) {
    CargoProperties p;
    p.mass = particles::total_mass(set);
    p.centre_of_gravity = particles::centre_of_mass(set);
    p.inertia = particles::inertia_tensor(set, p.centre_of_gravity);
    p.particles = set.size();
    return p;
}

ParticleCargoModel::ParticleCargoModel(std::unique_ptr<cargo::ParticleCargo> cargo)
    : cargo_(std::move(cargo)) {}

CargoProperties ParticleCargoModel::properties() const { return properties_of(cargo_->particles()); }

Wrench ParticleCargoModel::advance(const TankMotionInterval& interval) {
    if (std::abs(interval.t_begin - cargo_->time()) > 1e-9 * std::max(1.0, std::abs(interval.t_begin)))
        throw SimulationError(fmt::format(
            "co-simulation: the interval starts at t = {} s but the cargo is at t = {} s",
            interval.t_begin, cargo_->time()));
    const auto motion = [&](double t) { return interpolate(interval, t); };
    Wrench world;
    cargo_->advance(interval.t_end, motion, 0.0, &world);
    return world;
}

std::vector<std::uint8_t> ParticleCargoModel::save_state() const {
    std::ostringstream out(std::ios::binary);
    io::write_checkpoint(out, *cargo_, "co-simulation state");
    const std::string bytes = out.str();
    return {bytes.begin(), bytes.end()};
}

std::unique_ptr<ParticleCargoModel> ParticleCargoModel::clone() const {
    auto copy = std::make_unique<ParticleCargoModel>(std::make_unique<cargo::ParticleCargo>(
        cargo_->tank(), cargo_->particles(), cargo_->dem().config(), cargo_->time_step(),
        cargo_->gravity_world()));
    copy->restore_state(save_state());
    return copy;
}

void ParticleCargoModel::restore_state(std::span<const std::uint8_t> state) {
    std::istringstream in(std::string(state.begin(), state.end()), std::ios::binary);
    auto checkpoint = io::read_checkpoint(in, "co-simulation state");
    auto set = checkpoint.particles;
    auto fresh = std::make_unique<cargo::ParticleCargo>(cargo_->tank(), std::move(set),
                                                        cargo_->dem().config(),
                                                        cargo_->time_step(),
                                                        cargo_->gravity_world());
    io::restore_checkpoint(*fresh, std::move(checkpoint));
    cargo_ = std::move(fresh);
}

}  // namespace cargodyn::cosim
