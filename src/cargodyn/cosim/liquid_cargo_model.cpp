#include "cargodyn/cosim/liquid_cargo_model.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/io/liquid_checkpoint.hpp"

#include <fmt/core.h>

#include <cmath>
#include <sstream>

namespace cargodyn::cosim {

namespace {

/// A new cargo in the state of `cargo` (particles, densities, still surface, time) whose SPH step
/// starts afresh, as one read from a checkpoint does.
std::unique_ptr<cargo::LiquidCargo> rebuilt(const cargo::LiquidCargo& cargo) {
    cargo::LiquidFill state{cargo.particles(), cargo.fluid(), cargo.fill_surface_height()};
    auto copy = std::make_unique<cargo::LiquidCargo>(cargo.tank(), std::move(state),
                                                     cargo.sph().config(), cargo.gravity_world());
    copy->set_time(cargo.time());
    return copy;
}

}  // namespace

LiquidCargoModel::LiquidCargoModel(std::unique_ptr<cargo::LiquidCargo> cargo) {
    if (!cargo) throw SimulationError("co-simulation: LiquidCargoModel needs a cargo");
    // a cargo that has stepped (settling) keeps the neighbour lists of an earlier build, and their
    // order is the order of the sums; rebuilt from its state alone, it continues exactly as the
    // same state read from the cache or cloned for a `cargodyn serve` session does, so an
    // in-process and a TCP run give the same bits
    cargo_ = rebuilt(*cargo);
}

CargoProperties LiquidCargoModel::properties() const {
    const auto& set = cargo_->particles();
    CargoProperties p;
    p.mass = particles::total_mass(set);
    p.centre_of_gravity = particles::centre_of_mass(set);
    // point masses: a liquid particle has no rotational inertia of its own (inertia = 0)
    Mat3 inertia = Mat3::Zero();
    for (std::size_t i = 0; i < set.size(); ++i) {
        const Vec3 r = set.x[i] - p.centre_of_gravity;
        inertia += set.mass[i] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    }
    p.inertia = inertia;
    p.particles = set.size();
    return p;
}

Wrench LiquidCargoModel::advance(const TankMotionInterval& interval) {
    if (std::abs(interval.t_begin - cargo_->time()) >
        1e-9 * std::max(1.0, std::abs(interval.t_begin)))
        throw SimulationError(fmt::format(
            "co-simulation: the interval starts at t = {} s but the liquid cargo is at t = {} s",
            interval.t_begin, cargo_->time()));
    if (!(interval.t_end > interval.t_begin))
        throw SimulationError(fmt::format(
            "co-simulation: empty exchange interval [{}, {}] s", interval.t_begin, interval.t_end));
    // the cargo's clock is the interval's, so the last step lands on t_end bit for bit
    cargo_->set_time(interval.t_begin);
    const auto motion = [&](double t) { return interpolate(interval, t); };
    Wrench world;
    cargo_->advance(interval.t_end, motion, 0.0, &world);
    return world;
}

std::vector<std::uint8_t> LiquidCargoModel::save_state() const {
    std::ostringstream out(std::ios::binary);
    io::write_liquid_checkpoint(out, *cargo_, "co-simulation state");
    const std::string bytes = out.str();
    return {bytes.begin(), bytes.end()};
}

void LiquidCargoModel::restore_state(std::span<const std::uint8_t> state) {
    std::istringstream in(std::string(state.begin(), state.end()), std::ios::binary);
    auto checkpoint = io::read_liquid_checkpoint(in, "co-simulation state");
    auto fresh = std::make_unique<cargo::LiquidCargo>(cargo_->tank(), std::move(checkpoint.state),
                                                      cargo_->sph().config(),
                                                      cargo_->gravity_world());
    fresh->set_time(checkpoint.time);
    cargo_ = std::move(fresh);
}

std::unique_ptr<LiquidCargoModel> LiquidCargoModel::clone() const {
    // the constructor rebuilds the copy once more: twice the SPH set-up, once per server session
    return std::make_unique<LiquidCargoModel>(rebuilt(*cargo_));
}

}  // namespace cargodyn::cosim
