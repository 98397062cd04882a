// A liquid in a box tank under a constant horizontal acceleration a, settled with damping of the
// motion relative to the tank (which leaves the steady state unchanged) and then run undamped.
// References: the free surface is normal to g - a, slope dz/dx = -a/g, and the liquid's force on
// the tank is m (g - a) (d'Alembert; validation-data.md 2a, "Steady acceleration test").
// In a box the tilt moves the liquid's centre by dx_c = L^2 tan(theta) / (12 h) while the surface
// touches neither floor nor lid (validation-data.md 2a), which gives the slope as an integral of
// the whole liquid; a least-squares line through the highest particle of each dx column (wall
// columns left out) measures the surface itself, with the scatter of a particle surface.
// Tolerances from issue 5: slope within 3 % (from the centre), horizontal force within 2 % of
// m a. The fitted surface line is a cross-check, held to 10 %: the highest particle of a column
// carries the residual slosh and the wall meniscus as well as the tilt (measured 6 %).
// Quasi-two-dimensional: 0.4 x 0.04 x 0.3 m, 4 particles across, 1600 particles at dx = 1 cm,
// boundary-particle walls; c0 = 10 m/s (compression 1 %). Settled for 0.6 s with damping 14 1/s,
// critical for the first slosh mode (7.1 rad/s; what is left decays as exp(-7.1 t)), then measured
// over 0.2 s.
#include "cargodyn/cargo/prescribed_motion.hpp"
#include "validation/sph/sph_scene.hpp"

#include <gtest/gtest.h>

namespace cargodyn {
namespace {

TEST(SphConstantAcceleration, SurfaceTiltsToAOverGAndForceIsMassTimesA) {
    constexpr double slope_tolerance = 0.03;
    constexpr double force_tolerance = 0.02;
    constexpr double dx = 0.01, depth = 0.1, c0 = 10.0;  // [m], [m], [m/s]
    constexpr double a = 0.2 * standard_gravity;       // [m/s^2]
    const Vec3 size(0.4, 0.04, 0.3);
    auto cargo = test::box_of_liquid(size, depth, test::water(dx, c0));
    const double mass = particles::total_mass(cargo.particles());
    const auto motion = cargo::make_constant_acceleration(Vec3(a, 0.0, 0.0), 0.1, Vec3::Zero());
    const auto at = [&](double t) { return motion->at(t); };

    constexpr double fit_tolerance = 0.10;
    const double x_still = particles::centre_of_mass(cargo.particles()).x();

    // settle under the acceleration (the damping acts on the velocity relative to the tank)
    cargo.advance(0.6, at, 14.0);
    const Wrench w = cargo.advance(0.8, at);

    const double shift = particles::centre_of_mass(cargo.particles()).x() - x_still;
    const double slope = 12.0 * depth * shift / (size.x() * size.x());
    EXPECT_NEAR(slope, -a / standard_gravity, slope_tolerance * a / standard_gravity);
    const double fitted = test::free_surface_slope(cargo, -0.5 * size.x(), 0.5 * size.x());
    EXPECT_NEAR(fitted, -a / standard_gravity, fit_tolerance * a / standard_gravity);
    ::testing::Test::RecordProperty("slope_from_centre", std::to_string(slope));
    ::testing::Test::RecordProperty("slope_fitted", std::to_string(fitted));
    ::testing::Test::RecordProperty("force_x_over_m_a", std::to_string(-w.force.x() / (mass * a)));
    EXPECT_NEAR(w.force.x(), -mass * a, force_tolerance * mass * a);
    EXPECT_NEAR(w.force.z(), -mass * standard_gravity, force_tolerance * mass * a);
}

}  // namespace
}  // namespace cargodyn
