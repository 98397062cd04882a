// Rolling resistance: a sphere rolling on a plane decelerates at the rate its coefficient sets.
// Model (dem/tangential_spring.hpp, rolling_torque): constant torque, Ai et al. 2011 model A,
// M_r = -mu_r R_eff |F_n| omega_rel / |omega_rel|; against a wall R_eff = R and omega_rel = omega.
// Reference: on a horizontal floor F_n = m g; the contact friction F (along the motion, x)
// keeps it rolling (v = R omega_y), so m dv/dt = F and I domega_y/dt = -R F - mu_r R m g.
// Eliminating F: dv/dt = -mu_r g / (1 + I/(m R^2)) = -(5/7) mu_r g for a solid sphere
// (I = 2/5 m R^2). Rolling without slip needs |F| = m |dv/dt| = (5/7) mu_r m g <= mu m g, so
// mu_r <= 1.4 mu (here mu = 0.5).
// Tolerance 0.1 % on the deceleration: on a flat floor the model is the analytic equation itself
// once F_n = m g (the sphere starts at its rest overlap, and the first contact's small transient
// has decayed in the 0.1 s before the measurement); the clamp that keeps the torque from
// reversing the spin within a step acts only within one step of standstill (at mu_r = 0.1 the
// speed falls from 0.5 to 0.08 m/s by the end, some 0.1 s from it). Measured: a ratio of
// 1.0000000 to seven digits for both laws and both coefficients (a constant torque and a
// constant normal force: velocity Verlet integrates the constant deceleration exactly). Negative control: mu_r = 0 keeps the speed (|a| below 0.1 % of the
// mu_r = 0.02 case; measured 0).
#include "support/dem_scene.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace cargodyn {
namespace {

struct Rolling {
    double deceleration;  // -dv/dt along the motion [m/s^2]
    double slip_speed;    // |v + omega x (-R z)| at the contact [m/s]
};

/// A sphere of radius 1 cm set rolling at 0.5 m/s along x on the floor of a box, gravity -z.
Rolling roll_on_floor(double mu_roll, const char* law) {
    const double r = 0.01, g = standard_gravity, v0 = 0.5;
    dem::Material m = test::linear_material(0.5, 0.5, 1e6);
    m.parameters<dem::HertzMindlin>().young_modulus = 5e7;
    m.rolling_friction = mu_roll;
    particles::ParticleSet set;
    const double sag = test::sphere_mass(r, m.density) * g / 1e6;  // rest overlap (linear law)
    set.add(Vec3(-0.4, 0, -0.1 + r - sag), r, m.density);
    set.v[0] = Vec3(v0, 0, 0);
    set.omega[0] = Vec3(0, v0 / r, 0);  // rolling: the contact point at rest
    auto config = test::config_for(m, law);
    const double dt = dem::stable_time_step(config, r, 0.02);
    auto cargo = test::make_box_cargo(Vec3(1, 0.2, 0.2), std::move(set), config, dt, Vec3(0, 0, -g));
    cargo.advance(0.1, test::at_rest);  // transient of the first contact
    const double v1 = cargo.particles().v[0].x();
    cargo.advance(0.5, test::at_rest);
    const auto& p = cargo.particles();
    const Vec3 contact_velocity = p.v[0] + p.omega[0].cross(Vec3(0, 0, -r));
    return {(v1 - p.v[0].x()) / 0.4, contact_velocity.norm()};
}

struct Case {
    double mu_roll;
    const char* law;
};

class RollingResistance : public ::testing::TestWithParam<Case> {};

TEST_P(RollingResistance, DeceleratesAtFiveSeventhsOfMuRollG) {
    const Case c = GetParam();
    const double expected = 5.0 / 7.0 * c.mu_roll * standard_gravity;
    const Rolling got = roll_on_floor(c.mu_roll, c.law);
    test::record_measuredf("%s, mu_r %g: a / (5/7 mu_r g) %.7f, slip %.2g m/s", c.law, c.mu_roll,
                           got.deceleration / expected, got.slip_speed);
    EXPECT_NEAR(got.deceleration, expected, 1e-3 * expected);
    EXPECT_LT(got.slip_speed, 1e-3) << "rolling without slip";
}

INSTANTIATE_TEST_SUITE_P(Dem, RollingResistance,
                         ::testing::Values(Case{0.02, "linear_spring_dashpot"}, Case{0.1, "linear_spring_dashpot"},
                                           Case{0.02, "hertz_mindlin"}, Case{0.1, "hertz_mindlin"}),
                         [](const auto& info) {  // "hertz_mindlin_mu_r_0_02"
                             std::string name = std::string(info.param.law) + "_mu_r_" + std::to_string(info.param.mu_roll);
                             name.erase(name.find_last_not_of('0') + 1);
                             for (char& c : name) c = c == '.' ? '_' : c;
                             return name;
                         });

// without rolling resistance nothing slows a sphere that rolls (the negative control)
TEST(RollingResistanceControl, NoCoefficientNoDeceleration) {
    const Rolling got = roll_on_floor(0.0, "hertz_mindlin");
    const double with = 5.0 / 7.0 * 0.02 * standard_gravity;
    test::record_measuredf("mu_r 0: deceleration %.3g m/s^2 (%.3g of the mu_r = 0.02 case)",
                           got.deceleration, got.deceleration / with);
    EXPECT_LT(std::abs(got.deceleration), 1e-3 * with);
}

}  // namespace
}  // namespace cargodyn
