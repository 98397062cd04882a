// Two-sphere head-on impact with the linear spring-dashpot law.
// Reference: damped linear oscillator (validation-data.md 2c): e = exp(-zeta pi / sqrt(1 - zeta^2)),
// contact duration t_c = pi / (omega0 sqrt(1 - zeta^2)), omega0 = sqrt(k / m*), m* = m / 2.
// Tolerance 1 % (issue 2); the time step is t_c / 2000 so step resolution is 0.05 %.
#include "support/dem_scene.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cargodyn {
namespace {

struct Impact {
    double restitution;
    double contact_time;
};

Impact head_on(double e, const char* law, dem::Material m, double speed) {
    const double r = 0.005;
    particles::ParticleSet set;
    set.add(Vec3(-r - 0.001, 0, 0), r, m.density);
    set.add(Vec3(r + 0.001, 0, 0), r, m.density);
    set.v[0] = Vec3(speed, 0, 0);
    set.v[1] = Vec3(-speed, 0, 0);
    const double m_eff = 0.5 * set.mass[0];
    const auto pair = dem::make_pair<dem::LinearSpringDashpot>(m, m);
    const double tc = dem::LinearSpringDashpot::contact_time(pair, m_eff);
    const double dt = tc / 2000.0;
    auto cargo = test::make_box_cargo(Vec3(0.5, 0.5, 0.5), std::move(set), test::config_for(m, law), dt);
    (void)e;

    double t_start = -1.0, t_end = -1.0;
    for (int k = 0; k < 20000 && t_end < 0.0; ++k) {
        cargo.advance(cargo.time() + dt, test::at_rest);
        const bool touching = cargo.dem().contact_count() > 0;
        if (touching && t_start < 0.0) t_start = cargo.time();
        if (!touching && t_start >= 0.0) t_end = cargo.time();
    }
    const auto& p = cargo.particles();
    const double rebound = (p.v[1] - p.v[0]).norm();
    return {rebound / (2.0 * speed), t_end - t_start};
}

class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, ReboundOverImpactSpeedAndContactTimeMatchTheOscillator) {
    const double e = GetParam();
    const dem::Material m = test::linear_material(e, 0.0);
    const auto pair = dem::make_pair<dem::LinearSpringDashpot>(m, m);
    const double m_eff = 0.5 * test::sphere_mass(0.005, m.density);
    const double tc = dem::LinearSpringDashpot::contact_time(pair, m_eff);
    // the reference duration, written out: pi / (sqrt(k/m*) sqrt(1 - zeta^2))
    const double zeta = -std::log(e) / std::sqrt(M_PI * M_PI + std::log(e) * std::log(e));
    EXPECT_NEAR(tc, M_PI / (std::sqrt(1e5 / m_eff) * std::sqrt(1 - zeta * zeta)), 1e-12);

    const Impact got = head_on(e, "linear_spring_dashpot", m, 0.5);
    test::record_measuredf("e = %g: %.5f (ratio %.4f), t_c ratio %.4f", e, got.restitution,
                           got.restitution / e, got.contact_time / tc);
    EXPECT_NEAR(got.restitution, e, 0.01 * e);
    EXPECT_NEAR(got.contact_time, tc, 0.01 * tc);
}

INSTANTIATE_TEST_SUITE_P(Dem, Restitution, ::testing::Values(0.3, 0.6, 0.9));

}  // namespace
}  // namespace cargodyn
