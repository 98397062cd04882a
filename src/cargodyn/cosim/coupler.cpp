#include "cargodyn/cosim/coupler.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/cargo/rigid_cargo_model.hpp"

#include <fmt/core.h>

#include <cmath>

namespace cargodyn::cosim {

namespace {
double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

Coupler::Coupler(cargo::CargoModel& cargo, const CouplerConfig& config, const cargo::CargoProperties& rigid)
    : cargo_(cargo), config_(config), rigid_(rigid) {
    if (!(config.exchange_interval > 0.0))
        throw SimulationError("co-simulation: the exchange interval must be positive");
}

void Coupler::begin(vehicle::Truck& truck) {
    const auto clock_start = std::chrono::steady_clock::now();
    const double ratio = config_.exchange_interval / truck.timestep();
    if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 0.5)
        throw SimulationError(fmt::format(
            "co-simulation: the exchange interval {} s is not a whole multiple of the vehicle step {} s",
            config_.exchange_interval, truck.timestep()));
    started_ = true;
    interval_start_ = truck.time();
    start_motion_ = truck.tank_motion();
    hold_initial_wrench(truck);
    coupling_seconds_ += seconds_since(clock_start);
}

void Coupler::hold_initial_wrench(vehicle::Truck& truck) const {
    // first interval: with the split, particles and rigid twin weigh the same at rest; without
    // it, the vehicle holds the rigid cargo's wrench (its weight) until the first exchange, so
    // that the loaded truck does not start from an unloaded tank
    truck.set_cargo_wrench(config_.rigid_split
                               ? Wrench{}
                               : cargo::rigid_cargo_wrench(rigid_, truck.tank_motion(), config_.gravity_world));
}

std::optional<ExchangeRecord> Coupler::advance_interval(vehicle::Truck& truck, vehicle::Manoeuvre& manoeuvre) {
    if (!started_) begin(truck);
    // the vehicle first, over the interval, with the wrench of the last exchange held
    const double end = interval_start_ + config_.exchange_interval - 0.5 * truck.timestep();
    while (truck.time() < end) {
        if (manoeuvre.finished()) return std::nullopt;
        manoeuvre.before_step(truck);
        truck.step();
        manoeuvre.after_step(truck);
    }
    if (manoeuvre.finished()) return std::nullopt;
    return exchange(truck);
}

const ExchangeRecord& Coupler::exchange(vehicle::Truck& truck) {
    const auto clock_start = std::chrono::steady_clock::now();
    const double t = truck.time();
    if (std::abs(t - (interval_start_ + config_.exchange_interval)) > 0.5 * truck.timestep())
        throw SimulationError(fmt::format(
            "co-simulation: an exchange at t = {} s, but the interval from {} s ends at {} s", t,
            interval_start_, interval_start_ + config_.exchange_interval));
    // then the cargo, over the same interval, its tank motion interpolated between the ends
    cargo::TankMotionInterval interval{interval_start_, t, start_motion_, truck.tank_motion()};
    const auto cargo_start = std::chrono::steady_clock::now();
    ExchangeRecord r;
    r.time = t;
    r.cargo = cargo_.advance(interval);
    const double in_cargo = seconds_since(cargo_start);
    cargo_seconds_ += in_cargo;
    r.motion = interval.end;
    if (config_.rigid_split) {
        r.rigid = cargo::mean_rigid_cargo_wrench(rigid_, interval, config_.gravity_world);
        r.applied = {r.cargo.force - r.rigid.force, r.cargo.torque - r.rigid.torque};
    } else {
        r.applied = r.cargo;
    }
    if (!r.applied.force.allFinite() || !r.applied.torque.allFinite())
        throw SimulationError(fmt::format("co-simulation: non-finite cargo wrench at t = {} s", t));
    truck.set_cargo_wrench(r.applied);
    records_.push_back(r);
    interval_start_ = t;
    start_motion_ = interval.end;
    coupling_seconds_ += seconds_since(clock_start) - in_cargo;
    return records_.back();
}

CouplerState Coupler::save_state() const {
    return {started_, interval_start_, start_motion_, cargo_.save_state()};
}

void Coupler::restore_state(const CouplerState& state) {
    cargo_.restore_state(state.cargo);
    started_ = state.started;
    interval_start_ = state.interval_start;
    start_motion_ = state.start_motion;
}

vehicle::BodyMass equivalent_rigid_body(const cargo::CargoProperties& cargo, const Vec3& reference_point) {
    vehicle::BodyMass b;
    b.mass = cargo.mass;
    b.centre = reference_point + cargo.centre_of_gravity;
    b.inertia = Vec3(cargo.inertia(0, 0), cargo.inertia(1, 1), cargo.inertia(2, 2));
    b.products = Vec3(cargo.inertia(0, 1), cargo.inertia(0, 2), cargo.inertia(1, 2));
    return b;
}

}  // namespace cargodyn::cosim
