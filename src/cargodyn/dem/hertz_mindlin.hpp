// Hertz normal contact with Mindlin tangential stiffness and restitution damping, as in
// LIGGGHTS "model hertz tangential history" (Di Renzo & Di Maio 2004; Tsuji et al. 1992 damping).
#pragma once

#include "cargodyn/dem/material.hpp"

#include <cmath>
#include <numbers>

namespace cargodyn::dem {

struct HertzMindlin {
    static constexpr const char* keyword = "hertz_mindlin";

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
    static Pair make_pair(const Material& a, const Material& b) {
        const double ey = 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.young_modulus +
                                 (1.0 - b.poisson_ratio * b.poisson_ratio) / b.young_modulus);
        const double gs =
            1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.young_modulus +
                   2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.young_modulus);
        return {ey, gs, beta_of(std::sqrt(a.restitution * b.restitution)),
                std::sqrt(a.friction * b.friction), std::sqrt(a.rolling_friction * b.rolling_friction),
                std::sqrt(4.0 * gs / ey)};
    }
    /// The tank wall is rigid (steel against granulate): only the particle's compliance counts.
    static Pair make_wall_pair(const Material& a) {
        const double ey = a.young_modulus / (1.0 - a.poisson_ratio * a.poisson_ratio);
        const double gs = a.young_modulus / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio));
        return {ey, gs, beta_of(a.restitution), a.wall_friction, a.rolling_friction,
                std::sqrt(4.0 * gs / ey)};
    }

    struct Result {
        double normal_force;
        double kt, ct;
    };
    static Result evaluate(const Pair& p, double overlap, double effective_radius,
                           double effective_mass, double normal_speed) {
        constexpr double sqrt_5_6 = 0.91287092917527685576;
        const double a = std::sqrt(effective_radius * overlap);  // contact radius
        const double sn = 2.0 * p.effective_young * a;           // normal stiffness dF/d(overlap)
        const double st = 8.0 * p.effective_shear * a;
        const double gn = -2.0 * sqrt_5_6 * p.beta * std::sqrt(sn * effective_mass);
        const double gt = gn * p.stiffness_ratio_sqrt;  // sqrt(st m) = sqrt(st / sn) sqrt(sn m)
        const double fn = (4.0 / 3.0) * p.effective_young * a * overlap - gn * normal_speed;
        return {fn, st, gt};
    }

    /// Rayleigh time of a sphere [s]: the time-step scale of Hertz contact (Li et al. 2005).
    static double rayleigh_time(double radius, double density, double young, double poisson) {
        const double shear = young / (2.0 * (1.0 + poisson));
        return std::numbers::pi * radius * std::sqrt(density / shear) /
               (0.1631 * poisson + 0.8766);
    }

    /// The law's time scale for spheres of `radius` of material `m` [s], which the stable step is
    /// a fraction of (stable_time_step): the Rayleigh time.
    static double time_scale(const Material& m, double radius) {
        return rayleigh_time(radius, m.density, m.young_modulus, m.poisson_ratio);
    }
};

}  // namespace cargodyn::dem
