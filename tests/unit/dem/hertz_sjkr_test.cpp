// The cohesive law hertz_sjkr (dem/hertz_sjkr.hpp) against its formula and its statics.
// References: LIGGGHTS' "cohesion sjkr": F = F_Hertz - k A, A the area of the circle in which
// two spheres intersect (written here from the intersection geometry, a^2 = r_i^2 - x^2 with
// x = (d^2 + r_i^2 - r_j^2) / (2 d) the plane of the circle from centre i, not from the law's
// product formula); for a sphere on a plane A = pi (r^2 - d^2); the load the Coulomb cap sees is
// the Hertz force alone (LIGGGHTS' default). Tolerance 1e-12 relative: two algebraic forms of one
// quantity differ by round-off. The statics: two spheres pulled together
// by cohesion, without gravity, come to rest where the Hertz repulsion equals k A (solved here
// by bisection); tolerance 0.1 % of the overlap (the damped oscillation has decayed to below
// 1e-6 of it after the 0.1 s run; measured 0.000 %).
#include "cargodyn/dem/contact_law.hpp"

#include "support/dem_scene.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace cargodyn::dem {
namespace {

constexpr double pi = std::numbers::pi;

Material cohesive(double k) {
    Material m;
    m.parameters<HertzSjkr>().young_modulus = 5e6;
    m.parameters<HertzSjkr>().cohesion_energy_density = k;
    m.parameters<HertzMindlin>() = m.parameters<HertzSjkr>();
    return m;
}

/// Area of the circle in which spheres of radii ri, rj at distance d intersect [m^2].
double intersection_area(double ri, double rj, double d) {
    const double x = (d * d + ri * ri - rj * rj) / (2.0 * d);
    return pi * (ri * ri - x * x);
}

NormalContact between(double ri, double rj, double overlap) {
    const double d = ri + rj - overlap;
    return {overlap, d, ri, rj, ri * rj / (ri + rj), 1e-3, 0.0};
}

TEST(HertzSjkr, PairForceIsHertzLessCohesionTimesTheIntersectionArea) {
    const double k = 3e5;
    const Material m = cohesive(k);
    const auto sjkr = make_pair<HertzSjkr>(m, m);
    const auto hertz = make_pair<HertzMindlin>(m, m);
    for (const double overlap : {1e-6, 1e-5, 1e-4, 5e-4}) {
        const NormalContact c = between(0.005, 0.003, overlap);
        const double want = HertzMindlin::evaluate(hertz, c).normal_force -
                            k * intersection_area(0.005, 0.003, c.distance);
        const auto got = HertzSjkr::evaluate(sjkr, c);
        EXPECT_NEAR(got.normal_force, want, 1e-12 * std::abs(want) + 1e-18) << "overlap " << overlap;
        // the Coulomb cap sees the Hertz force alone (LIGGGHTS' default, tangential_reduce off)
        EXPECT_EQ(got.friction_load, HertzMindlin::evaluate(hertz, c).normal_force);
    }
}

TEST(HertzSjkr, WallForceIsHertzLessCohesionTimesTheCircleOnThePlane) {
    const double k = 3e5, r = 0.005;
    const Material m = cohesive(k);
    const auto sjkr = make_wall_pair<HertzSjkr>(m);
    const auto hertz = make_wall_pair<HertzMindlin>(m);
    for (const double overlap : {1e-6, 1e-4}) {
        const NormalContact c{overlap, r - overlap, r, 0.0, r, 1e-3, 0.0};
        const double a2 = 2.0 * r * overlap - overlap * overlap;  // r^2 - (r - overlap)^2
        const double want = HertzMindlin::evaluate(hertz, c).normal_force - k * pi * a2;
        EXPECT_NEAR(HertzSjkr::evaluate(sjkr, c).normal_force, want, 1e-12 * std::abs(want));
    }
}

TEST(HertzSjkr, WithoutCohesionItIsHertzMindlinBitForBit) {
    const Material m = cohesive(0.0);
    const auto sjkr = make_pair<HertzSjkr>(m, m);
    const auto hertz = make_pair<HertzMindlin>(m, m);
    NormalContact c = between(0.005, 0.004, 2e-5);
    c.normal_speed = -0.1;
    const auto a = HertzSjkr::evaluate(sjkr, c), b = HertzMindlin::evaluate(hertz, c);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.normal_force), std::bit_cast<std::uint64_t>(b.normal_force));
    EXPECT_EQ(a.kt, b.kt);
    EXPECT_EQ(a.ct, b.ct);
}

TEST(HertzSjkr, TwoSpheresComeToRestWhereHertzBalancesCohesion) {
    const double r = 0.005, k = 1e5;
    Material m = cohesive(k);
    m.restitution = 0.1;
    m.friction = 0.0;

    // the overlap at which the static force vanishes: F(overlap) < 0 below it (cohesion wins)
    const auto pair = make_pair<HertzSjkr>(m, m);
    const auto net = [&](double overlap) {
        return HertzSjkr::evaluate(pair, between(r, r, overlap)).normal_force;
    };
    double lo = 1e-9, hi = 0.5 * r;
    ASSERT_LT(net(lo), 0.0);
    ASSERT_GT(net(hi), 0.0);
    for (int i = 0; i < 200; ++i) (net(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
    const double expected = 0.5 * (lo + hi);

    particles::ParticleSet set;
    set.add(Vec3(-r + 0.5e-5, 0, 0), r, m.density);
    set.add(Vec3(r - 0.5e-5, 0, 0), r, m.density);
    DemConfig config = test::config_for(m, HertzSjkr::keyword);
    const double dt = stable_time_step(config, r, 0.05);
    auto cargo = test::make_box_cargo(Vec3(0.1, 0.1, 0.1), std::move(set), config, dt);
    cargo.advance(0.1, test::at_rest);
    const auto& p = cargo.particles();
    const double overlap = 2.0 * r - (p.x[1] - p.x[0]).norm();
    std::printf("measured: rest overlap %.6g m, Hertz = k A at %.6g m (ratio %.6f)\n", overlap,
                expected, overlap / expected);
    EXPECT_NEAR(overlap, expected, 1e-3 * expected);
    EXPECT_GT(expected, 5 * 1e-5) << "cohesion pulled them well beyond the initial 1e-5 m";
}

}  // namespace
}  // namespace cargodyn::dem
