// Elastic Hertz impact of a sphere on a rigid plane: Chung & Ooi (2011) test 2 (validation-data.md
// 2c): delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), F_max = 4/3 E* sqrt(R*) delta_max^(3/2),
// t_c = 2.9432 delta_max / v with E* = E / (1 - nu^2), R* = R, m* = m. Tolerance 2 % (issue 2).
#include "support/dem_scene.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cargodyn {
namespace {

struct Alloy {
    const char* name;
    double young, poisson, density;
    double f_max, delta_max, t_c;  // Chung & Ooi table values [N, m, s]
};

class HertzImpact : public ::testing::TestWithParam<Alloy> {};

TEST_P(HertzImpact, PeakForceOverlapAndDurationMatchHertz) {
    const Alloy a = GetParam();
    const double radius = 0.1, speed = 0.2;
    dem::Material m;
    m.parameters<dem::HertzMindlin>().young_modulus = a.young;
    m.parameters<dem::HertzMindlin>().poisson_ratio = a.poisson;
    m.density = a.density;
    m.restitution = 1.0;
    m.friction = m.wall_friction = 0.0;

    const double mass = test::sphere_mass(radius, a.density);
    const double e_star = a.young / (1 - a.poisson * a.poisson);
    const double delta_max =
        std::pow(15 * mass * speed * speed / (16 * e_star * std::sqrt(radius)), 0.4);
    const double f_max = 4.0 / 3.0 * e_star * std::sqrt(radius) * std::pow(delta_max, 1.5);
    const double t_c = 2.9432 * delta_max / speed;
    // the formulas reproduce the published figures (3 significant digits)
    EXPECT_NEAR(f_max, a.f_max, 0.005 * a.f_max);
    EXPECT_NEAR(delta_max, a.delta_max, 0.005 * a.delta_max);
    EXPECT_NEAR(t_c, a.t_c, 0.005 * a.t_c);

    // sphere just above the floor of a 1 m box, moving down
    particles::ParticleSet set;
    set.add(Vec3(0, 0, -0.5 + radius + 1e-6), radius, a.density);
    set.v[0] = Vec3(0, 0, -speed);
    const double dt = t_c / 2000.0;
    auto cargo = test::make_box_cargo(Vec3(1, 1, 1), std::move(set),
                                      test::config_for(m, "hertz_mindlin"), dt);
    double peak_force = 0, peak_overlap = 0, t_start = -1, t_end = -1;
    for (int k = 0; k < 20000 && t_end < 0; ++k) {
        cargo.advance(cargo.time() + dt, test::at_rest);
        const double f = cargo.wrench().force.norm();
        peak_force = std::max(peak_force, f);
        peak_overlap = std::max(peak_overlap, cargo.dem().max_overlap());
        if (f > 0 && t_start < 0) t_start = cargo.time() - dt;  // contact began within the step
        if (f == 0 && t_start >= 0) t_end = cargo.time();
    }
    test::record_measuredf("%s: F_max %.5g N (Hertz %.5g), δ_max %.4g µm (%.4g), t_c %.4g µs "
                           "(%.4g), rebound %.4f",
                           a.name, peak_force, f_max, 1e6 * peak_overlap, 1e6 * delta_max,
                           1e6 * (t_end - t_start), 1e6 * t_c, cargo.particles().v[0].z() / speed);
    EXPECT_NEAR(peak_force, f_max, 0.02 * f_max) << a.name;
    EXPECT_NEAR(peak_overlap, delta_max, 0.02 * delta_max) << a.name;
    EXPECT_NEAR(t_end - t_start, t_c, 0.02 * t_c) << a.name;
    EXPECT_NEAR(cargo.particles().v[0].z(), speed, 0.01 * speed) << "elastic rebound";
}

INSTANTIATE_TEST_SUITE_P(ChungOoiTest2, HertzImpact,
                         ::testing::Values(Alloy{"aluminium", 70e9, 0.33, 2700, 11.47e3, 49.3e-6, 726e-6},
                                           Alloy{"magnesium", 40e9, 0.35, 1800, 7.233e3, 52.1e-6, 767e-6}));

}  // namespace
}  // namespace cargodyn
