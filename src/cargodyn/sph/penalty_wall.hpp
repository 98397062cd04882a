// Particle-mesh penalty wall for SPH particles: the tank mesh pushes a fluid particle, taken as a
// sphere of radius dx/2, with a linear spring-dashpot along the contact normal and no tangential
// force (free slip), the approach of Fleissner, Lehnart & Eberhard 2010 (Veh. Syst. Dyn. 48:3,
// section 2: SPH-mesh contact "handled by the same approach" as DEM-mesh contact).
// Reference: docs/models/sph.md, eqs. W1-W3.
#pragma once

#include "cargodyn/core/model_parameter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

namespace cargodyn::sph {

/// Normal force of a wall on one fluid particle: F = max(0, k delta - c v_n).
struct PenaltyWall {
    static constexpr std::string_view keyword = "penalty";

    /// The method's scenario parameters (also those of the backstop behind boundary particles).
    struct Parameters {
        double wall_stiffness_factor = 1.0;  ///< k = factor rho0 c0^2 dx [-]
        double wall_damping_ratio = 0.5;     ///< zeta of the wall spring-dashpot [-]
        bool operator==(const Parameters&) const = default;
    };
    static constexpr std::array<NumberParameter<Parameters>, 2> parameters = {{
        {.key = "wall_stiffness_factor", .member = &Parameters::wall_stiffness_factor},
        {.key = "wall_damping_ratio", .member = &Parameters::wall_damping_ratio,
         .min_open = false},
    }};

    double radius;     ///< contact radius of a fluid particle, dx / 2 [m]
    double stiffness;  ///< k [N/m]
    double damping;    ///< c [N s/m]

    /// Stiffness k = factor rho0 c0^2 dx (a wall as stiff as a fluid cell of edge dx) and damping
    /// c = 2 zeta sqrt(k m) with m = rho0 dx^3 (sph.md, eq. W2).
    static PenaltyWall make(double spacing, double density, double speed_of_sound,
                            double stiffness_factor, double damping_ratio) {
        const double k = stiffness_factor * density * speed_of_sound * speed_of_sound * spacing;
        const double m = density * spacing * spacing * spacing;
        return {0.5 * spacing, k, 2.0 * damping_ratio * std::sqrt(k * m)};
    }

    /// Normal force magnitude [N] at overlap delta [m] and normal velocity v_n (positive away
    /// from the wall) [m/s]; never attractive.
    double force(double overlap, double normal_velocity) const {
        return std::max(0.0, stiffness * overlap - damping * normal_velocity);
    }

    /// Period of the undamped contact oscillation of a particle of mass m [s].
    double contact_period(double mass) const {
        return 2.0 * 3.14159265358979323846 * std::sqrt(mass / stiffness);
    }
};

}  // namespace cargodyn::sph
