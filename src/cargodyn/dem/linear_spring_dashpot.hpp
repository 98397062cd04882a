// Linear spring-dashpot normal contact with damping set from a coefficient of restitution
// (Cundall & Strack 1979; e = exp(-zeta pi / sqrt(1 - zeta^2)), see docs/models/dem_contact.md).
#pragma once

#include "cargodyn/dem/material.hpp"

#include <cmath>
#include <numbers>

namespace cargodyn::dem {

struct LinearSpringDashpot {
    static constexpr const char* keyword = "linear_spring_dashpot";

    struct Pair {
        double kn = 0.0;       ///< normal stiffness [N/m]
        double kt = 0.0;       ///< tangential stiffness [N/m]
        double zeta = 0.0;     ///< damping ratio from the restitution [-]
        double mu = 0.0;       ///< Coulomb coefficient [-]
        double mu_roll = 0.0;  ///< rolling resistance [-]
    };

    /// Damping ratio that gives restitution e for a linear oscillator.
    static double damping_ratio(double e) {
        const double l = std::log(e);
        return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
    }
    static Pair make_pair(const Material& a, const Material& b) {
        // springs in series; the geometric mean keeps a single-material table exact
        const double kn = 2.0 * a.normal_stiffness * b.normal_stiffness /
                          (a.normal_stiffness + b.normal_stiffness);
        const double ratio = 0.5 * (a.tangential_stiffness_ratio + b.tangential_stiffness_ratio);
        return {kn, ratio * kn, damping_ratio(std::sqrt(a.restitution * b.restitution)),
                std::sqrt(a.friction * b.friction), std::sqrt(a.rolling_friction * b.rolling_friction)};
    }
    static Pair make_wall_pair(const Material& a) {
        return {a.normal_stiffness, a.tangential_stiffness_ratio * a.normal_stiffness,
                damping_ratio(a.restitution), a.wall_friction, a.rolling_friction};
    }

    /// Normal force magnitude on i [N] (positive pushes apart; tensile forces are kept so that
    /// the restitution is exact, Schwager & Poschel 2007) and the tangential spring and dashpot.
    struct Result {
        double normal_force;
        double kt, ct;
    };
    static Result evaluate(const Pair& p, double overlap, double /*effective_radius*/,
                           double effective_mass, double normal_speed) {
        const double cn = 2.0 * p.zeta * std::sqrt(p.kn * effective_mass);
        const double ct = 2.0 * p.zeta * std::sqrt(p.kt * effective_mass);
        return {p.kn * overlap - cn * normal_speed, p.kt, ct};
    }

    /// Contact duration of a pair of effective mass m [s] (damped oscillator half period).
    static double contact_time(const Pair& p, double effective_mass) {
        const double w0 = std::sqrt(p.kn / effective_mass);
        return std::numbers::pi / (w0 * std::sqrt(1.0 - p.zeta * p.zeta));
    }

    /// The law's time scale for spheres of `radius` of material `m` [s], which the stable step is
    /// a fraction of (stable_time_step): the contact duration of two of them.
    static double time_scale(const Material& m, double radius) {
        const double mass = m.density * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
        return contact_time(make_pair(m, m), 0.5 * mass);
    }
};

}  // namespace cargodyn::dem
