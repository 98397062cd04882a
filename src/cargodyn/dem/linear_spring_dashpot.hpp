// Linear spring-dashpot normal contact with damping set from a coefficient of restitution
// (Cundall & Strack 1979; e = exp(-zeta pi / sqrt(1 - zeta^2)), see docs/models/dem_contact.md).
#pragma once

#include "cargodyn/core/model_parameter.hpp"
#include "cargodyn/dem/material.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace cargodyn::dem {

struct LinearSpringDashpot {
    static constexpr const char* keyword = "linear_spring_dashpot";

    /// The law's own material parameters.
    struct Parameters {
        double normal_stiffness = 1e5;                  ///< k_n [N/m]
        double tangential_stiffness_ratio = 2.0 / 7.0;  ///< k_t / k_n [-]
        bool operator==(const Parameters&) const = default;
    };
    static constexpr std::array<NumberParameter<Parameters>, 2> parameters = {{
        {.key = "normal_stiffness", .member = &Parameters::normal_stiffness, .unit = "N/m",
         .required = true},
        {.key = "tangential_stiffness_ratio", .member = &Parameters::tangential_stiffness_ratio,
         .min = 0.0, .max = 1.0},
    }};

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
    static Pair make_pair(const GrainProperties& a, const Parameters& pa,
                          const GrainProperties& b, const Parameters& pb) {
        // springs in series; the geometric mean keeps a single-material table exact
        const double kn = 2.0 * pa.normal_stiffness * pb.normal_stiffness /
                          (pa.normal_stiffness + pb.normal_stiffness);
        const double ratio =
            0.5 * (pa.tangential_stiffness_ratio + pb.tangential_stiffness_ratio);
        return {kn, ratio * kn, damping_ratio(std::sqrt(a.restitution * b.restitution)),
                std::sqrt(a.friction * b.friction), std::sqrt(a.rolling_friction * b.rolling_friction)};
    }
    static Pair make_wall_pair(const GrainProperties& a, const Parameters& pa) {
        return {pa.normal_stiffness, pa.tangential_stiffness_ratio * pa.normal_stiffness,
                damping_ratio(a.restitution), a.wall_friction, a.rolling_friction};
    }

    /// The normal force on i (positive pushes apart; tensile forces are kept so that the
    /// restitution is exact, Schwager & Poschel 2007) and the tangential spring and dashpot.
    static NormalForce evaluate(const Pair& p, const NormalContact& c) {
        const double cn = 2.0 * p.zeta * std::sqrt(p.kn * c.effective_mass);
        const double ct = 2.0 * p.zeta * std::sqrt(p.kt * c.effective_mass);
        const double fn = p.kn * c.overlap - cn * c.normal_speed;
        return {fn, fn, p.kt, ct};
    }

    /// Contact duration of a pair of effective mass m [s] (damped oscillator half period).
    static double contact_time(const Pair& p, double effective_mass) {
        const double w0 = std::sqrt(p.kn / effective_mass);
        return std::numbers::pi / (w0 * std::sqrt(1.0 - p.zeta * p.zeta));
    }

    /// The law's time scale for spheres of `radius` of material `m` [s], which the stable step is
    /// a fraction of (stable_time_step): the contact duration of two of them.
    static double time_scale(const GrainProperties& m, const Parameters& p, double radius) {
        const double mass = m.density * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
        return contact_time(make_pair(m, p, m, p), 0.5 * mass);
    }
};

}  // namespace cargodyn::dem
