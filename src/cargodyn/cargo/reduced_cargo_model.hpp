// The common frame of the reduced cargo models (equivalent mechanical models of a liquid or a
// granular bed, docs/models/reduced_cargo.md): the cargo is its rigid twin (the settled cargo's
// mass, centre of gravity and inertia, welded to the tank) plus a few moving elements per
// compartment (spring-masses, a sliding bed, a flowing heap) whose wrench on the tank beyond the
// twin's is added. The twin's part is bit for bit the wrench the coupler subtracts, so a coupled
// run exchanges exactly the elements' part; and at rest the model is the rigid twin.
//
// A derived model says how its elements move (step) and what they add to the wrench
// (extra_wrench);
// this class sub-steps the span of an advance, averages the wrench over it (the trapezoidal rule
// on the sub-steps) and saves and restores the state.
#pragma once

#include "cargodyn/cargo/cargo_model.hpp"
#include "cargodyn/cargo/rigid_cargo_model.hpp"

#include <span>
#include <vector>

namespace cargodyn::cargo {

/// Specific force (force per unit mass) on a point mass at rest in the tank frame at `r` [m, tank]:
/// R^T (g - a_O) - alpha x r - Omega x (Omega x r) [m/s^2, tank axes]. What a moving element adds
/// to it (its relative acceleration and the Coriolis term) is the element's own business.
inline Vec3 specific_force(const FrameLoads& l, const Vec3& r) {
    const Vec3& w = l.angular_velocity_tank;
    return l.gravity_tank - l.acceleration_tank - l.angular_acceleration_tank.cross(r) - w.cross(w.cross(r));
}

/// The tank-frame loads a fraction `s` in [0, 1] of the way from `a` to `b` (a sub-step's
/// inside: linear, as the accelerations of an exchange interval are).
FrameLoads lerp(const FrameLoads& a, const FrameLoads& b, double s);

class ReducedCargoModel : public CargoModel {
public:
    CargoProperties properties() const override { return rigid_.properties(); }
    double time() const override { return rigid_.time(); }
    /// The twin's mean wrench (Simpson's rule, as RigidCargoModel) plus the elements' (the
    /// trapezoidal rule over sub-steps of at most max_step).
    CargoWrench advance_to(double t_end, const MotionFunction& motion) override;
    /// The same over one exchange interval; the twin's part is mean_rigid_cargo_wrench.
    Wrench advance(const TankMotionInterval& interval) override;
    /// The clock and the elements' state, as doubles.
    std::vector<std::uint8_t> save_state() const override;
    void restore_state(std::span<const std::uint8_t> state) override;
    std::size_t steps_taken() const override { return steps_; }
    const geometry::TriangleMesh* tank() const override { return rigid_.tank(); }
    /// Where the cargo's centre of gravity is now: the twin's moved by the elements.
    Vec3 centre_of_gravity() const override;
    void add_summary_tail(io::JsonValue& summary) const override;

protected:
    /// `max_step` [s]: the longest sub-step the elements' integration allows.
    ReducedCargoModel(const CargoProperties& twin, geometry::TriangleMesh tank, double max_step,
                      Vec3 gravity_world);

    /// Advance the elements by `h` [s], the loads going linearly from `begin` to `end`.
    virtual void step(double h, const FrameLoads& begin, const FrameLoads& end) = 0;
    /// The elements' wrench on the tank beyond the twin's, about the tank origin [tank axes],
    /// in the current state under `loads` (the loads at the state's time).
    virtual Wrench extra_wrench(const FrameLoads& loads) const = 0;
    /// Mass times displacement of the elements from their rest positions [kg m, tank frame].
    virtual Vec3 moment_of_displacement() const = 0;
    /// The elements' state, every double of it, and its restoration (same length).
    virtual std::vector<double> element_state() const = 0;
    virtual void set_element_state(std::span<const double> state) = 0;
    /// The model's own fields of summary.json ("reduced" block).
    virtual void add_model_summary(io::JsonValue& /*reduced*/) const {}

private:
    /// The elements' mean extra wrench from time() to t_end, tank and world axes; does not move
    /// the clock.
    CargoWrench advance_elements(double t_end, const MotionFunction& motion);

    RigidCargoModel rigid_;
    double max_step_;
    Vec3 gravity_world_;
    std::size_t steps_ = 0;
};

}  // namespace cargodyn::cargo
