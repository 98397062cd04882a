// Quasi-static roll-plane model of the truck on a tilt table (UN R111, ISO 16333): the reference
// against which the MuJoCo truck's static rollover threshold is checked. The same bodies, joints
// and springs as make_truck_mjcf (front and rear frame halves on the torsion hinge, each axle on
// its roll joint, the tyres as vertical springs), linearised in the roll angles but exact in the
// tilt angle. Equations and assumptions: docs/models/rollover.md.
//
// Tilt convention: the platform is tilted by alpha about a longitudinal axis at ground level with
// its right side (-y) low, so in platform axes gravity is g (0, -sin alpha, -cos alpha). Roll
// angles are positive towards the low side (about +x: the left side rises); the high-side wheels
// are the left ones.
#pragma once

#include <array>

#include "cargodyn/vehicle/truck_parameters.hpp"

namespace cargodyn::vehicle {

/// Tilt angle at which a rigid vehicle lifts: the resultant of gravity passes through the
/// low-side contact line, atan(half_track / cog_height) [rad]. Lengths in m.
double rigid_tilt_angle(double half_track, double cog_height);

/// The axles, in the order of every two-element array here (as static_axle_loads).
enum class Axle { front = 0, rear = 1 };

/// Where the MuJoCo model allows two readings, which one the estimate takes.
struct RollPlaneOptions {
    /// false, as vehicle::Truck does: a tyre's normal force acts at the wheel's own contact point,
    /// which moves with the wheel, so the lateral tread deflection F_y / k_y shifts the vehicle
    /// and its load points together and leaves the roll moments unchanged. true: the normal force
    /// stays at the tread patch on the ground while the vehicle above shifts downhill by F_y / k_y
    /// (k_y = 2 C_Falpha0 / sigma_alpha per axle), which shortens the lever of the low tyres.
    bool normal_force_at_tread_patch = false;
};

/// The static equilibrium at one tilt angle.
struct RollPlaneState {
    double tilt_angle = 0.0;                 ///< alpha [rad]
    std::array<double, 2> sprung_roll{};     ///< front and rear frame halves, to the low side [rad]
    std::array<double, 2> axle_roll{};       ///< front and rear axle, to the low side [rad]
    std::array<double, 2> high_tyre_load{};  ///< normal load of the high-side wheel [N]
    std::array<double, 2> low_tyre_load{};   ///< normal load of the low-side wheel [N]
    std::array<bool, 2> lifted{};            ///< the high-side wheel is off the platform
    /// Tread deflection of each axle's tyres, F_y / k_y, uphill force over 2 C_Falpha0/sigma [m].
    std::array<double, 2> lateral_tyre_deflection{};
    /// The roll stiffness matrix is positive definite: a small extra tilt finds a new equilibrium.
    bool stable = true;
};

/// The equilibrium of `truck` (its rigid cargo in tank.cargo) at tilt angle alpha in [0, pi/2)
/// [rad], with each high-side wheel lifted where its load would be negative; past the last lift
/// `stable` is false. Throws ScenarioError for a truck check_truck_parameters rejects.
RollPlaneState tilt_table_state(const TruckParameters& truck, double tilt_angle,
                                const RollPlaneOptions& options = {});

/// The wheel lifts of a slow tilt from level until the truck tips.
struct TiltTableEstimate {
    double first_lift_angle = 0.0;  ///< the first high-side wheel leaves the platform [rad]
    double last_lift_angle = 0.0;   ///< the second one does; the truck tips [rad]
    Axle first_lifting_axle = Axle::rear;
    double static_rollover_threshold = 0.0;        ///< SRT = tan(last_lift_angle) [g]
    double rigid_static_rollover_threshold = 0.0;  ///< (T/2) / h of the rigid truck [g]
    /// The roll stiffness vanished before the last wheel lifted; last_lift_angle is that angle.
    bool limited_by_instability = false;
};

/// First and last lift angles of `truck` on the tilt table (bisection to 1e-10 rad). Throws
/// ScenarioError for a truck check_truck_parameters rejects, Error if no wheel lifts below 90 deg.
TiltTableEstimate tilt_table_estimate(const TruckParameters& truck,
                                      const RollPlaneOptions& options = {});

}  // namespace cargodyn::vehicle
