// Hertz-Mindlin contact with simplified JKR cohesion, as LIGGGHTS "model hertz tangential history
// cohesion sjkr": while two surfaces touch, an attractive normal force k A, k the cohesion energy
// density [J/m^3] and A the area of the circle in which the two spheres intersect,
//   A = pi a^2,  a^2 = ((r_i + r_j)^2 - d^2) (d^2 - (r_i - r_j)^2) / (4 d^2)
// (d the distance of the centres; a sphere and a plane at distance d: a^2 = r^2 - d^2). The
// Coulomb cap and the rolling resistance see the normal force with the cohesion in it: that is
// LIGGGHTS with "cohesion sjkr tangential_reduce on"; its default (off) leaves the cohesion out of
// the cap (docs/validation.md, "Cohesion against LIGGGHTS 3.8 (same bed)"). For cement, flour and
// damp granulate (docs/models/dem_contact.md).
#pragma once

#include "cargodyn/dem/hertz_mindlin.hpp"

#include <array>
#include <numbers>

namespace cargodyn::dem {

struct HertzSjkr {
    static constexpr const char* keyword = "hertz_sjkr";

    /// Hertz-Mindlin's parameters and the cohesion energy density.
    struct Parameters : HertzMindlin::Parameters {
        double cohesion_energy_density = 0.0;  ///< k [J/m^3]
    };
    static constexpr std::array<NumberParameter<Parameters>, 3> parameters = {{
        {.key = "young_modulus", .member = &Parameters::young_modulus, .unit = "Pa",
         .required = true},
        {.key = "poisson_ratio", .member = &Parameters::poisson_ratio, .min = 0.0, .max = 0.5,
         .min_open = false, .max_open = true},
        {.key = "cohesion_energy_density", .member = &Parameters::cohesion_energy_density,
         .unit = "J/m^3", .min_open = false, .required = true},
    }};

    struct Pair {
        HertzMindlin::Pair hertz;
        double cohesion = 0.0;  ///< k [J/m^3]
        double mu = 0.0;
        double mu_roll = 0.0;
    };

    static Pair make_pair(const GrainProperties& a, const Parameters& pa, const GrainProperties& b,
                          const Parameters& pb) {
        const HertzMindlin::Pair h = HertzMindlin::make_pair(a, pa, b, pb);
        // LIGGGHTS takes k per type pair; for two materials the geometric mean, as for friction
        return {h, std::sqrt(pa.cohesion_energy_density * pb.cohesion_energy_density), h.mu,
                h.mu_roll};
    }
    static Pair make_wall_pair(const GrainProperties& a, const Parameters& pa) {
        const HertzMindlin::Pair h = HertzMindlin::make_wall_pair(a, pa);
        return {h, pa.cohesion_energy_density, h.mu, h.mu_roll};
    }

    /// Area of the contact circle [m^2].
    static double contact_area(const NormalContact& c) {
        const double d2 = c.distance * c.distance;
        if (c.radius_j == 0.0) return std::numbers::pi * (c.radius_i * c.radius_i - d2);
        const double sum = c.radius_i + c.radius_j, difference = c.radius_i - c.radius_j;
        return std::numbers::pi * (sum * sum - d2) * (d2 - difference * difference) / (4.0 * d2);
    }

    using Result = HertzMindlin::Result;
    static Result evaluate(const Pair& p, const NormalContact& c) {
        Result r = HertzMindlin::evaluate(p.hertz, c);
        r.normal_force -= p.cohesion * contact_area(c);
        return r;
    }

    /// Cohesion adds no stiffness: the Rayleigh time, as for Hertz-Mindlin.
    static double time_scale(const GrainProperties& m, const Parameters& p, double radius) {
        return HertzMindlin::time_scale(m, p, radius);
    }
};

}  // namespace cargodyn::dem
