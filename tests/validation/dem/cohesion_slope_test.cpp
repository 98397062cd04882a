// A cohesive granulate holds a steeper slope than a cohesionless one: a column of spheres
// (a simple-cubic block of 240 spheres of 5 mm, 0.084 m long and 0.105 m high, against the end
// wall of a long flat box) collapses under gravity for 1 s; its final slope is the angle of the
// line from the top of the deposit to its toe (the front of the farthest sphere on the floor).
// Reference: column-collapse experiments and DEM (Lajeunesse et al. 2004; Abramian et al. 2020
// for cohesive columns): a cohesionless column spreads, its run-out set by the momentum of the
// collapse, and spheres without rolling resistance roll far, so its slope lies well below the
// angle of repose; cohesion keeps part of the column standing once the cohesive stress of the
// contacts is of the order of the weight stress of the column, rho g H ~ 1.5e3 Pa here. The law
// must change the bulk behaviour, in the right direction: tolerance, the cohesive slope (k = 2e5
// J/m^3) at least 15 degrees steeper and the cohesionless one below 25 degrees (measured 9.5 and
// 36.0 degrees).
#include "cargodyn/dem/contact_law.hpp"

#include "support/dem_scene.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace cargodyn {
namespace {

/// Final slope [deg] of the column after `duration` [s], with cohesion energy density k.
double collapse_slope(double k, double duration) {
    const double r = 0.005;
    dem::Material m;
    m.restitution = 0.3;
    m.friction = 0.5;
    m.wall_friction = 0.5;
    m.parameters<dem::HertzSjkr>().young_modulus = 5e6;
    m.parameters<dem::HertzSjkr>().cohesion_energy_density = k;

    // the block: 8 x 3 x 10 sites of a simple-cubic lattice of spacing 2.1 r from the end wall,
    // each sphere moved off its site by up to 0.04 r along the box (a perfect lattice stands)
    const double length = 0.3, width = 0.0315, height = 0.13, spacing = 2.1 * r;
    particles::ParticleSet set;
    unsigned state = 12345;
    const auto jitter = [&state, r] {
        state = state * 1664525u + 1013904223u;
        return 0.04 * r * (2.0 * (state >> 8) / double(1u << 24) - 1.0);
    };
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 3; ++j)
            for (int l = 0; l < 10; ++l)
                set.add(Vec3(-0.5 * length + 0.5 * spacing + spacing * i + jitter(),
                             -0.5 * width + 0.5 * spacing + spacing * j,
                             -0.5 * height + 0.5 * spacing + spacing * l),
                        r, m.density);
    const std::size_t n = set.size();
    auto config = test::config_for(m, dem::HertzSjkr::keyword);
    const double dt = dem::stable_time_step(config, r, 0.1);
    auto cargo = test::make_box_cargo(Vec3(length, width, height), std::move(set), config, dt,
                                      Vec3(0, 0, -standard_gravity));
    cargo.advance(duration, test::at_rest);

    // the deposit: its top (highest sphere top) and its toe (farthest sphere front on the floor)
    const auto& p = cargo.particles();
    double top = -1e9, toe = -1e9;
    for (std::size_t i = 0; i < n; ++i) {
        top = std::max(top, p.x[i].z() + r);
        if (p.x[i].z() < -0.5 * height + 2 * r) toe = std::max(toe, p.x[i].x() + r);
    }
    const double rise = top - (-0.5 * height), run = toe - (-0.5 * length);
    return std::atan2(rise, run) * 180.0 / std::numbers::pi;
}

TEST(CohesionSlope, ACohesiveColumnStandsSteeperThanACohesionlessOne) {
    const double loose = collapse_slope(0.0, 1.0);
    const double cohesive = collapse_slope(2e5, 1.0);
    test::record_measuredf("final slope %.1f deg without cohesion, %.1f deg with k = 2e5 J/m^3",
                           loose, cohesive);
    EXPECT_LT(loose, 25.0);
    EXPECT_GT(cohesive, loose + 15.0);
}

}  // namespace
}  // namespace cargodyn
