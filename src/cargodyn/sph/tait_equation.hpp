// Tait equation of state of weakly compressible SPH: p = B [(rho / rho0)^gamma - 1],
// B = c0^2 rho0 / gamma (Monaghan 1994, J. Comput. Phys. 110:399, eq. 3.6; Batchelor 1967).
// Reference: docs/models/sph.md, "Equation of state".
#pragma once

#include <cmath>

namespace cargodyn::sph {

/// Pressure from density and back, for a liquid of reference density rho0 and speed of sound c0.
struct TaitEquation {
    double reference_density;  ///< rho0 [kg/m^3]
    double speed_of_sound;     ///< c0 at rho0 [m/s]
    double gamma = 7.0;        ///< polytropic exponent [-]

    /// B = c0^2 rho0 / gamma [Pa].
    double stiffness() const {
        return speed_of_sound * speed_of_sound * reference_density / gamma;
    }

    /// Pressure at density rho [Pa], relative to the free surface (zero at rho0).
    double pressure(double rho) const {
        const double ratio = rho / reference_density;
        if (gamma == 7.0) {  // the common case without std::pow
            const double r2 = ratio * ratio, r3 = r2 * ratio;
            return stiffness() * (r3 * r3 * ratio - 1.0);
        }
        return stiffness() * (std::pow(ratio, gamma) - 1.0);
    }

    /// Density at pressure p [kg/m^3] (the inverse of pressure()); p > -B.
    double density(double p) const {
        return reference_density * std::pow(1.0 + p / stiffness(), 1.0 / gamma);
    }
};

}  // namespace cargodyn::sph
