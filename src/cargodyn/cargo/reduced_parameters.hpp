// The parameters of the reduced cargo models as plain structs, for the scenario and the fit
// (the models themselves: reduced_liquid_model.hpp, reduced_granular_model.hpp;
// docs/models/reduced_cargo.md).
#pragma once

namespace cargodyn::cargo {

/// One sloshing mode as a spring-mass: a point mass moving along one horizontal tank axis,
/// relative to the tank, on a spring of stiffness m w^2, its weight acting where it is.
struct SloshMode {
    double frequency = 0.0;      ///< natural angular frequency w_n [rad/s]
    double mass = 0.0;           ///< moving mass m_n [kg]
    double height = 0.0;         ///< of the mass above the liquid's centre of gravity [m]
    double damping_ratio = 0.0;  ///< zeta_n [-]

    bool operator==(const SloshMode&) const = default;
};

/// What a granular bed is made of and how it moves, the same in every compartment; in the
/// scenario's units (degrees, hertz), so that a scenario written back reads the same.
struct HeapParameters {
    double friction = 0.4;            ///< Coulomb coefficient, bed on the floor [-]
    double clearance_along = 0.0;     ///< the bed's travel to the end stop, each way along x [m]
    double clearance_across = 0.0;    ///< the same across (y) [m]
    double stop_frequency_hz = 20.0;  ///< natural frequency of the bed on a stop [Hz]
    double restitution = 0.5;         ///< of the bed against a stop [-]
    /// The angle of repose: the steepest the free surface stands against the apparent horizontal
    /// before it flows, along x and across [deg] (atan 0.5). Fitted apart: a bed flows along a
    /// long tank and across a narrow one at different effective angles.
    double repose_angle_along_deg = 26.565;
    double repose_angle_across_deg = 26.565;
    /// The share of the bed that flows when the surface stands past the repose [-], in [0, 1]:
    /// the surface layer slides like a block on an incline, g (sin d - tan(repose) cos d) with d
    /// the excess tilt, and the bed's centre accelerates at this share of that.
    double flowing_fraction = 0.5;

    bool operator==(const HeapParameters&) const = default;
};

}  // namespace cargodyn::cargo
