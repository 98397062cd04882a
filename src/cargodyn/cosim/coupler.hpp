// The co-simulation master: owns the exchange interval and advances vehicle and cargo interval by
// interval (advance_interval). The vehicle goes first over an exchange interval, the manoeuvre
// controlling each of its steps, with the cargo wrench held from the previous one; then the
// cargo follows over the same interval, its tank motion interpolated between the two exchange
// points, and returns the mean wrench the vehicle will hold over the next interval.
//
// Design note (added-mass split, docs/cosim.md): the vehicle model carries the equivalent rigid
// cargo (same mass, centre and inertia) as a welded body, integrated implicitly with the truck;
// the coupler hands the vehicle only the difference between the particle wrench and the wrench
// that rigid body exerts under the same motion. A purely explicit exchange of the whole cargo
// wrench lags the cargo's inertia by one interval and is unstable when the cargo is heavier than
// the truck (10 t on 8 t here); the split leaves only the sloshing part explicit.
#pragma once

#include "cargodyn/cargo/cargo_model.hpp"
#include "cargodyn/vehicle/manoeuvre.hpp"
#include "cargodyn/vehicle/truck.hpp"
#include "cargodyn/vehicle/truck_parameters.hpp"

#include <chrono>
#include <optional>
#include <vector>

namespace cargodyn::cosim {

struct CouplerConfig {
    double exchange_interval = 1e-3;  ///< H [s]; a whole multiple of the vehicle step
    Vec3 gravity_world = Vec3(0.0, 0.0, -standard_gravity);
    /// true: the vehicle carries the rigid equivalent and gets particle minus rigid (default);
    /// false: the vehicle carries no cargo body and gets the whole particle wrench.
    bool rigid_split = true;
};

/// What crossed the interface at one exchange point.
struct ExchangeRecord {
    double time = 0.0;        ///< end of the interval [s]
    Wrench cargo;             ///< particle cargo on the tank, mean over the interval [world]
    Wrench rigid;             ///< the rigid equivalent under the same motion [world]
    Wrench applied;           ///< held by the vehicle over the next interval [world]
    TankMotion motion;        ///< tank motion at the exchange point
};

/// What the Coupler carries from one interval to the next, with the cargo's own state, for
/// checkpoints of a coupled run. The wrench held over the current interval lives in the truck
/// (vehicle::TruckState::cargo_wrench).
struct CouplerState {
    bool started = false;
    double interval_start = 0.0;       ///< [s]
    TankMotion start_motion;           ///< tank motion at interval_start
    std::vector<std::uint8_t> cargo;   ///< cargo::CargoModel::save_state()
};

class Coupler {
public:
    /// `rigid` is the equivalent rigid cargo the vehicle model carries; without the split, its
    /// wrench is what the vehicle holds over the first interval, before any exchange.
    Coupler(cargo::CargoModel& cargo, const CouplerConfig& config, const cargo::CargoProperties& rigid);

    /// One exchange interval of the co-simulation: the truck's steps up to the interval's end,
    /// `manoeuvre` controlling each (driver before, monitors after), with the wrench of the
    /// previous exchange held; then the cargo follows over the same interval and the exchange
    /// sets the wrench the truck holds over the next one. Returns the exchange, or nothing when
    /// the manoeuvre finished before it (a wrench from after the last step would act on nothing).
    /// The interval's end is a time, not a step count, so a run restored between two steps
    /// continues the interval it was in. A manoeuvre is a loop of these until it is finished.
    std::optional<ExchangeRecord> advance_interval(vehicle::Truck& truck, vehicle::Manoeuvre& manoeuvre);
    /// Set the wrench the truck holds until the first exchange: zero with the split, else the
    /// rigid cargo's (its weight), so that the truck is loaded from the start. begin() sets it
    /// again; call this before the truck's steady run (vehicle::Manoeuvre) as well.
    void hold_initial_wrench(vehicle::Truck& truck) const;

    /// Saved between vehicle steps; restore_state() also restores the cargo model. The records
    /// are output, not state: restoring leaves them as they are.
    CouplerState save_state() const;
    void restore_state(const CouplerState& state);

    const std::vector<ExchangeRecord>& records() const { return records_; }
    double cargo_seconds() const { return cargo_seconds_; }      ///< wall time in the cargo
    double coupling_seconds() const { return coupling_seconds_; }  ///< wall time exchanging
    std::size_t intervals() const { return records_.size(); }

private:
    /// The first interval starts at the truck's time; checks that H is a whole number of steps.
    void begin(vehicle::Truck& truck);
    /// The exchange at the end of the current interval, where the truck must stand.
    const ExchangeRecord& exchange(vehicle::Truck& truck);

    cargo::CargoModel& cargo_;
    CouplerConfig config_;
    cargo::CargoProperties rigid_;
    bool started_ = false;
    double interval_start_ = 0.0;
    TankMotion start_motion_;
    std::vector<ExchangeRecord> records_;
    double cargo_seconds_ = 0.0;
    double coupling_seconds_ = 0.0;
};

/// The vehicle's equivalent rigid cargo body for cargo properties in the tank frame (tank axes
/// parallel to the vehicle's), its centre placed relative to the tank reference point.
vehicle::BodyMass equivalent_rigid_body(const cargo::CargoProperties& cargo, const Vec3& reference_point);

}  // namespace cargodyn::cosim
