// Sphere on an incline (gravity tilted by theta in the tank frame, floor of a box).
// Reference (validation-data.md 2c): rolls without slip iff tan(theta) <= 3.5 mu with
// a = 5/7 g sin(theta); otherwise slides with a = g (sin(theta) - mu cos(theta)).
// Tolerance 1 % on the acceleration (issue 2), measured after the contact transient.
#include "support/dem_scene.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cargodyn {
namespace {

struct Motion {
    double acceleration;  // down the slope [m/s^2]
    double slip_speed;    // |v - omega x r| at the contact [m/s]
};

Motion on_incline(double theta, double mu, const char* law) {
    const double r = 0.01, g = standard_gravity;
    dem::Material m = test::linear_material(0.5, mu, 1e6);
    m.parameters<dem::HertzMindlin>().young_modulus = 5e7;
    const Vec3 gravity(g * std::sin(theta), 0, -g * std::cos(theta));
    particles::ParticleSet set;
    const double sag = test::sphere_mass(r, m.density) * g * std::cos(theta) / 1e6;
    set.add(Vec3(-0.4, 0, -0.1 + r - sag), r, m.density);
    auto config = test::config_for(m, law);
    const double dt = dem::stable_time_step(config, r, 0.02);
    auto cargo = test::make_box_cargo(Vec3(1, 0.2, 0.2), std::move(set), config, dt, gravity);
    cargo.advance(0.1, test::at_rest);  // transient of the first contact
    const double v1 = cargo.particles().v[0].x();
    cargo.advance(0.3, test::at_rest);
    const auto& p = cargo.particles();
    const double v2 = p.v[0].x();
    const Vec3 contact_velocity = p.v[0] + p.omega[0].cross(Vec3(0, 0, -r));
    return {(v2 - v1) / 0.2, contact_velocity.norm()};
}

struct Case {
    double theta_deg, mu;
    const char* law;
};

class Incline : public ::testing::TestWithParam<Case> {};

TEST_P(Incline, RollsBelowTheLimitSlidesAbove) {
    const Case c = GetParam();
    const double theta = c.theta_deg * M_PI / 180.0, g = standard_gravity;
    const bool rolls = std::tan(theta) <= 3.5 * c.mu;
    const double expected = rolls ? 5.0 / 7.0 * g * std::sin(theta)
                                  : g * (std::sin(theta) - c.mu * std::cos(theta));
    const Motion got = on_incline(theta, c.mu, c.law);
    test::record_measuredf("%s %g°, %s: a / analytic %.5f, slip %.2g m/s", c.law, c.theta_deg,
                           rolls ? "rolls" : "slides", got.acceleration / expected, got.slip_speed);
    EXPECT_NEAR(got.acceleration, expected, 0.01 * expected);
    if (rolls)
        EXPECT_LT(got.slip_speed, 1e-3) << "rolling without slip";
    else
        EXPECT_GT(got.slip_speed, 0.05) << "sliding";
}

INSTANTIATE_TEST_SUITE_P(Dem, Incline,
                         ::testing::Values(Case{20, 0.2, "linear_spring_dashpot"},
                                           Case{33, 0.2, "linear_spring_dashpot"},
                                           Case{40, 0.2, "linear_spring_dashpot"},
                                           Case{20, 0.2, "hertz_mindlin"},
                                           Case{45, 0.2, "hertz_mindlin"}));

}  // namespace
}  // namespace cargodyn
