// A rigid cargo welded to the tank: the wrench it puts on the tank under a given motion. It is
// the cargo model of a rigid run (the twin of a settled particle cargo: same mass, centre of
// gravity and inertia), and the baseline the coupler subtracts from a moving cargo's wrench, as
// the vehicle model carries this body itself (docs/cosim.md, "Added-mass split").
#pragma once

#include "cargodyn/cargo/cargo_model.hpp"

namespace cargodyn::cargo {

/// Force and torque of the rigid cargo on the tank, about the tank reference point, world frame:
/// F = m (g - a_c), T = r_c x F - (J alpha + Omega x J Omega), with r_c the centre of gravity
/// relative to the reference point and J the inertia about the centre, both turned into world.
Wrench rigid_cargo_wrench(const CargoProperties& cargo, const TankMotion& motion,
                          const Vec3& gravity_world);

/// Mean of rigid_cargo_wrench over an exchange interval (Simpson's rule on the interpolated
/// motion; exact for accelerations linear in time).
Wrench mean_rigid_cargo_wrench(const CargoProperties& cargo, const TankMotionInterval& interval,
                               const Vec3& gravity_world);

class RigidCargoModel final : public CargoModel {
public:
    /// `tank` is kept for the run's tank.vtp only.
    RigidCargoModel(const CargoProperties& properties, geometry::TriangleMesh tank,
                    Vec3 gravity_world = Vec3(0.0, 0.0, -standard_gravity));

    CargoProperties properties() const override { return properties_; }
    double time() const override { return time_; }
    /// Simpson's rule over [time(), t_end] on the motion at both ends and the middle, in world
    /// and (each sample turned by its own orientation) tank axes.
    CargoWrench advance_to(double t_end, const MotionFunction& motion) override;
    /// mean_rigid_cargo_wrench of the interval: bit for bit what the coupler subtracts, so the
    /// vehicle of a rigid run gets exactly zero.
    Wrench advance(const TankMotionInterval& interval) override;
    /// The clock: a rigid cargo has no other state.
    std::vector<std::uint8_t> save_state() const override;
    void restore_state(std::span<const std::uint8_t> state) override;
    std::unique_ptr<CargoModel> clone() const override;

    std::string kind() const override { return "rigid"; }
    std::string label() const override;
    const geometry::TriangleMesh* tank() const override { return &tank_; }

private:
    CargoProperties properties_;
    geometry::TriangleMesh tank_;
    Vec3 gravity_world_;
    double time_ = 0.0;
};

}  // namespace cargodyn::cargo
