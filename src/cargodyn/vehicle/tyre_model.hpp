// The tyre model family: what every tyre model is given and returns. Low-count family (four
// tyres per step), so a plain abstract class (house-style B.6); the members: tyre_models.hpp.
#pragma once

#include <memory>

namespace cargodyn::vehicle {

/// Motion of the contact patch, in the wheel's road frame (x along the wheel heading projected
/// on the road, y to the left, z the road normal).
struct ContactKinematics {
    double longitudinal_velocity = 0.0;  ///< V_x of the wheel centre over the road [m/s]
    double lateral_velocity = 0.0;       ///< V_y of the contact point (no spin part) [m/s]
    double rolling_velocity = 0.0;       ///< Omega r_e, circumferential speed of the tread [m/s]
    double friction = 0.8;               ///< road friction coefficient mu [-]
};

/// Road-plane forces of one tyre (the normal force is the caller's vertical model).
struct TyreForces {
    double longitudinal = 0.0;   ///< F_x along the wheel heading [N]
    double lateral = 0.0;        ///< F_y [N]
    double aligning_moment = 0.0;  ///< M_z about the road normal [N m]
    double slip_ratio = 0.0;     ///< relaxed kappa' used for F_x [-]
    double slip_angle = 0.0;     ///< relaxed alpha' used for F_y [rad]
};

/// One tyre with its own transient (relaxation) state.
class TyreModel {
public:
    virtual ~TyreModel() = default;
    /// Forces from the current transient state at the given kinematics and normal load [N].
    virtual TyreForces forces(const ContactKinematics& kinematics, double normal_load) const = 0;
    /// Advance the transient state over dt [s] with the kinematics held.
    virtual void advance(const ContactKinematics& kinematics, double dt) = 0;
    /// Set the transient state to its steady value for these kinematics.
    virtual void reset(const ContactKinematics& kinematics) = 0;
    virtual std::unique_ptr<TyreModel> clone() const = 0;
};

}  // namespace cargodyn::vehicle
