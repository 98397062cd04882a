// Hertz normal contact with Mindlin tangential stiffness and restitution damping, as in
// LIGGGHTS "model hertz tangential history" (Di Renzo & Di Maio 2004; Tsuji et al. 1992 damping).
#pragma once

#include "cargodyn/core/model_parameter.hpp"
#include "cargodyn/dem/material.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace cargodyn::dem {

struct HertzMindlin {
    static constexpr const char* keyword = "hertz_mindlin";

    /// The law's own material parameters.
    struct Parameters {
        double young_modulus = 5e6;  ///< [Pa]
        double poisson_ratio = 0.3;  ///< [-]
        bool operator==(const Parameters&) const = default;
    };
    static constexpr std::array<NumberParameter<Parameters>, 2> parameters = {{
        {.key = "young_modulus", .member = &Parameters::young_modulus, .unit = "Pa",
         .required = true},
        {.key = "poisson_ratio", .member = &Parameters::poisson_ratio, .min = 0.0, .max = 0.5,
         .min_open = false, .max_open = true},
    }};

    struct Pair {
        double effective_young = 0.0;  ///< E* [Pa]
        double effective_shear = 0.0;  ///< G* [Pa]
        double beta = 0.0;             ///< ln e / sqrt(ln^2 e + pi^2) [-]
        double mu = 0.0;
        double mu_roll = 0.0;
        double stiffness_ratio_sqrt = 0.0;  ///< sqrt(S_t / S_n) = sqrt(4 G* / E*) [-]
    };

    static double beta_of(double e) {
        const double l = std::log(e);
        return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
    }
    static Pair make_pair(const GrainProperties& a, const Parameters& pa,
                          const GrainProperties& b, const Parameters& pb) {
        const double ey = 1.0 / ((1.0 - pa.poisson_ratio * pa.poisson_ratio) / pa.young_modulus +
                                 (1.0 - pb.poisson_ratio * pb.poisson_ratio) / pb.young_modulus);
        const double gs =
            1.0 / (2.0 * (2.0 - pa.poisson_ratio) * (1.0 + pa.poisson_ratio) / pa.young_modulus +
                   2.0 * (2.0 - pb.poisson_ratio) * (1.0 + pb.poisson_ratio) / pb.young_modulus);
        return {ey, gs, beta_of(std::sqrt(a.restitution * b.restitution)),
                std::sqrt(a.friction * b.friction), std::sqrt(a.rolling_friction * b.rolling_friction),
                std::sqrt(4.0 * gs / ey)};
    }
    /// The tank wall is rigid (steel against granulate): only the particle's compliance counts.
    static Pair make_wall_pair(const GrainProperties& a, const Parameters& pa) {
        const double ey = pa.young_modulus / (1.0 - pa.poisson_ratio * pa.poisson_ratio);
        const double gs =
            pa.young_modulus / (2.0 * (2.0 - pa.poisson_ratio) * (1.0 + pa.poisson_ratio));
        return {ey, gs, beta_of(a.restitution), a.wall_friction, a.rolling_friction,
                std::sqrt(4.0 * gs / ey)};
    }

    static NormalForce evaluate(const Pair& p, const NormalContact& c) {
        constexpr double sqrt_5_6 = 0.91287092917527685576;
        const double a = std::sqrt(c.effective_radius * c.overlap);  // contact radius
        const double sn = 2.0 * p.effective_young * a;  // normal stiffness dF/d(overlap)
        const double st = 8.0 * p.effective_shear * a;
        const double gn = -2.0 * sqrt_5_6 * p.beta * std::sqrt(sn * c.effective_mass);
        const double gt = gn * p.stiffness_ratio_sqrt;  // sqrt(st m) = sqrt(st / sn) sqrt(sn m)
        const double fn = (4.0 / 3.0) * p.effective_young * a * c.overlap - gn * c.normal_speed;
        return {fn, fn, st, gt};
    }

    /// Rayleigh time of a sphere [s]: the time-step scale of Hertz contact (Li et al. 2005).
    static double rayleigh_time(double radius, double density, double young, double poisson) {
        const double shear = young / (2.0 * (1.0 + poisson));
        return std::numbers::pi * radius * std::sqrt(density / shear) /
               (0.1631 * poisson + 0.8766);
    }

    /// The law's time scale for spheres of `radius` of material `m` [s], which the stable step is
    /// a fraction of (stable_time_step): the Rayleigh time.
    static double time_scale(const GrainProperties& m, const Parameters& p, double radius) {
        return rayleigh_time(radius, m.density, p.young_modulus, p.poisson_ratio);
    }
};

}  // namespace cargodyn::dem
