// The wrench a rigid cargo welded to the tank puts on it, for a given tank motion: what the
// equivalent rigid body in the vehicle model exerts, and the baseline the coupler subtracts
// from the particle wrench (docs/cosim.md, "Added-mass split").
#pragma once

#include "cargodyn/cosim/cargo_model.hpp"

namespace cargodyn::cosim {

/// Force and torque of the rigid cargo on the tank, about the tank reference point, world frame:
/// F = m (g - a_c), T = r_c x F - (J alpha + Omega x J Omega), with r_c the centre of gravity
/// relative to the reference point and J the inertia about the centre, both turned into world.
Wrench rigid_cargo_wrench(const CargoProperties& cargo, const TankMotion& motion,
                          const Vec3& gravity_world);

/// Mean of rigid_cargo_wrench over an exchange interval (Simpson's rule on the interpolated
/// motion; exact for accelerations linear in time).
Wrench mean_rigid_cargo_wrench(const CargoProperties& cargo, const TankMotionInterval& interval,
                               const Vec3& gravity_world);

}  // namespace cargodyn::cosim
