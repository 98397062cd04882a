// The cargo side of the co-simulation as one interface: advance one exchange interval given the
// tank motion, return the cargo wrench averaged over it; save and restore state. Implemented by
// the particle cargo in process and by the TCP client that talks to `cargodyn serve`
// (docs/cosim.md, docs/cosim-protocol.md). Like FMI's DoStep, collapsed into one call.
#pragma once

#include "cargodyn/core/rigid_motion.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace cargodyn::cosim {

/// Tank motion at both ends of an exchange interval. The cargo side interpolates inside it:
/// acceleration and angular acceleration linearly, velocity, angular velocity, position and
/// orientation consistently with them (see interpolate()).
struct TankMotionInterval {
    double t_begin = 0.0;  ///< [s]
    double t_end = 0.0;    ///< [s]
    TankMotion begin;      ///< world frame
    TankMotion end;        ///< world frame
};

/// Mass properties of the cargo, for the equivalent rigid body and the handshake.
struct CargoProperties {
    double mass = 0.0;                       ///< [kg]
    Vec3 centre_of_gravity = Vec3::Zero();   ///< [m, tank frame]
    Mat3 inertia = Mat3::Zero();             ///< about the centre of gravity [kg m^2, tank frame]
    std::uint64_t particles = 0;
};

class CargoModel {
public:
    virtual ~CargoModel() = default;
    virtual CargoProperties properties() const = 0;
    /// Advance from interval.t_begin (the model's current time) to interval.t_end. Returns the
    /// cargo's wrench on the tank, averaged over the interval: force [N] and torque [N m] about
    /// the tank reference point (tank-frame origin), both in WORLD coordinates.
    virtual Wrench advance(const TankMotionInterval& interval) = 0;
    /// Opaque state for checkpoints of a coupled run.
    virtual std::vector<std::uint8_t> save_state() const = 0;
    virtual void restore_state(std::span<const std::uint8_t> state) = 0;
    /// Current time [s].
    virtual double time() const = 0;
};

/// Tank motion at time t inside an interval: accelerations linear in time, velocities their
/// integrals (quadratic), position cubic, orientation rotated from the begin pose by the
/// integrated angular velocity (exact for constant angular acceleration about a fixed axis).
TankMotion interpolate(const TankMotionInterval& interval, double t);

}  // namespace cargodyn::cosim
