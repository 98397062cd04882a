// A liquid in a box tank under a constant horizontal acceleration a, settled with damping of the
// motion relative to the tank (which leaves the steady state unchanged) and then run undamped.
// References: the free surface is normal to g - a, slope dz/dx = -a/g, and the liquid's force on
// the tank is m (g - a) (d'Alembert; validation-data.md 2a, "Steady acceleration test").
// In a box the tilt moves the liquid's centre by dx_c = L^2 tan(theta) / (12 h) while the surface
// touches neither floor nor lid (validation-data.md 2a), which gives the slope as an integral of
// the whole liquid; a least-squares line through the highest particle of each dx column (wall
// columns left out) measures the surface itself, with the scatter of a particle surface.
// Quasi-two-dimensional: 0.4 x 0.04 x 0.3 m, 4 particles across, 1600 particles at dx = 1 cm,
// boundary-particle walls; c0 = 10 m/s (compression 1 %). Settled for 0.6 s with damping 14 1/s,
// critical for the first slosh mode (omega_1 = 7.1 rad/s), which leaves a slosh decaying as
// (1 + omega_1 t) exp(-omega_1 t): at 0.6 s F_x still swings by 9 % of m a about its mean, the
// centre slope by 13 %, and undamped the swing decays only by the scheme's viscosity, as
// exp(-0.57 t) (measured: a fit of a decaying cosine to F_x over 3 s gives mean 1.0006 m a,
// omega 7.17 rad/s, amplitude 0.092 m a, rate 0.57 1/s; the old 0.2 s window, a quarter period,
// read 0.981 m a from that swing alone). So every figure is averaged over one whole period of
// the first mode, T_1 = 2 pi / omega_1 with omega_1^2 = g k tanh(k h), k = pi / L (linear
// theory; the sloshing test holds this scene's frequency to 0.2 %), sampled every T_1 / 88.
// Error budget of a one-period mean (in units of the swing A): the decay within the window leaves
// at most A lambda / omega_1 = 0.073 A, the window's 0.8 % mismatch with the scheme's frequency
// 0.008 A; plus the fitted offset of the mean. Tolerances: F_x 1 % of m a (0.73 % + 0.07 % +
// 0.06 %; measured 0.37 %), F_z 1 % of m a (measured 0.05 %), slope from the centre 2 % (1.0 %
// from the 13 % swing, 0.6 % fitted offset; measured 1.2 %). The fitted surface line is a
// cross-check, held to 10 % (measured 2.1 %; it read 6.3 % at one instant): the highest particle
// of a column carries the wall meniscus and the particle scatter as well as the tilt, for which
// there is no budget to tighten it by.
#include "cargodyn/cargo/prescribed_motion.hpp"
#include "support/measured.hpp"
#include "validation/sph/sph_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cargodyn {
namespace {

/// Period of the first sloshing mode of a box of length L filled to h, linear theory [s].
double first_mode_period(double length, double depth) {
    const double k = std::numbers::pi / length;
    return 2.0 * std::numbers::pi / std::sqrt(standard_gravity * k * std::tanh(k * depth));
}

TEST(SphConstantAcceleration, SurfaceTiltsToAOverGAndForceIsMassTimesA) {
    constexpr double slope_tolerance = 0.02;
    constexpr double force_tolerance = 0.01;
    constexpr double fit_tolerance = 0.10;
    constexpr double dx = 0.01, depth = 0.1, c0 = 10.0;  // [m], [m], [m/s]
    constexpr double a = 0.2 * standard_gravity;       // [m/s^2]
    constexpr int samples = 88;                        // per period
    const Vec3 size(0.4, 0.04, 0.3);
    auto cargo = test::box_of_liquid(size, depth, test::water(dx, c0));
    const double mass = particles::total_mass(cargo.particles());
    const auto motion = cargo::make_constant_acceleration(Vec3(a, 0.0, 0.0), 0.1, Vec3::Zero());
    const auto at = [&](double t) { return motion->at(t); };
    const double x_still = particles::centre_of_mass(cargo.particles()).x();

    // settle under the acceleration (the damping acts on the velocity relative to the tank)
    constexpr double settled = 0.6;  // [s]
    cargo.advance(settled, at, 14.0);
    const double period = first_mode_period(size.x(), depth);
    Vec3 force = Vec3::Zero();
    double slope = 0.0, fitted = 0.0;
    for (int k = 1; k <= samples; ++k) {
        force += cargo.advance(settled + k * period / samples, at).force / samples;
        const double shift = particles::centre_of_mass(cargo.particles()).x() - x_still;
        slope += 12.0 * depth * shift / (size.x() * size.x()) / samples;
        fitted += test::free_surface_slope(cargo, -0.5 * size.x(), 0.5 * size.x()) / samples;
    }

    const double slope_exact = -a / standard_gravity;
    EXPECT_NEAR(slope, slope_exact, slope_tolerance * a / standard_gravity);
    EXPECT_NEAR(fitted, slope_exact, fit_tolerance * a / standard_gravity);
    EXPECT_NEAR(force.x(), -mass * a, force_tolerance * mass * a);
    EXPECT_NEAR(force.z(), -mass * standard_gravity, force_tolerance * mass * a);
    test::record_measuredf("over T_1 = %.3f s: slope %.4f (%.1f %%), fitted %.4f (%.1f %%), "
                           "F_x / (m a) = %.4f, F_z / (m g) = %.5f",
                           period, slope, 100.0 * std::abs(slope / slope_exact - 1.0), fitted,
                           100.0 * std::abs(fitted / slope_exact - 1.0), -force.x() / (mass * a),
                           -force.z() / (mass * standard_gravity));
}

}  // namespace
}  // namespace cargodyn
