// A liquid at rest in a closed quasi-two-dimensional box (0.1 x 0.04 x 0.3 m, 4 particles across,
// 800 particles at dx = 1 cm, boundary-particle walls), settled from the hydrostatic lattice fill.
// References: hydrostatics, p(z) = rho0 g (z_s - z) with z_s the still surface of the fill, and
// statics, the walls carry the weight W = m g with no net horizontal force or moment about the
// tank centre (validation-data.md 2b). Tolerances from issue 5: pressure within 2 % of the
// bottom pressure rho0 g H in every lattice layer (the kernel's truncation at the free surface
// offsets the surface by a fraction of dx); wrench within 0.5 % of W (W L for moments), averaged
// over 0.2 s, 2.5 acoustic periods 4 H / c0; the free surface (highest particle centre) moves less
// than 0.1 dx (1 mm) over 0.5 s here and over 10 s in the long test (label validate_long). Mass
// is conserved exactly: constant particle masses, no particle leaves the tank.
// Speed of sound 10 m/s: compression rho0 g H / (rho0 c0^2) = 2 %.
#include "validation/sph/sph_scene.hpp"

#include <gtest/gtest.h>

namespace cargodyn {
namespace {

constexpr double dx = 0.01;       // [m]
constexpr double depth = 0.2;     // still depth H [m]: 20 layers
constexpr double c0 = 10.0;       // speed of sound [m/s]
const Vec3 size(0.1, 0.04, 0.3);  // interior [m]
constexpr double floor_z = -0.15;

const cargo::LiquidCargo& settled() {
    static const cargo::LiquidCargo cargo = [] {
        auto c = test::box_of_liquid(size, depth, test::water(dx, c0));
        cargo::SettlingParams params;
        params.min_time = 0.3;
        params.max_time = 0.3;
        cargo::settle(c, params);
        return c;
    }();
    return cargo;
}

TEST(SphHydrostatic, PressureFollowsDepthWithinTwoPercent) {
    constexpr double tolerance = 0.02;  // of rho0 g H
    auto cargo = settled();
    cargo.advance(0.1, test::at_rest);
    const double surface = cargo.fill_surface_height()[0];
    const double bottom_pressure = 1000.0 * standard_gravity * depth;
    const int layers = static_cast<int>(std::round(depth / dx));
    const auto p = test::layer_pressure(cargo, floor_z, layers);
    double worst = 0.0;
    for (int k = 0; k < layers; ++k) {
        const double z = floor_z + (k + 0.5) * dx;
        const double expected = 1000.0 * standard_gravity * (surface - z);
        worst = std::max(worst, std::abs(p[k] - expected) / bottom_pressure);
        EXPECT_NEAR(p[k], expected, tolerance * bottom_pressure) << "layer " << k << " z " << z;
    }
    ::testing::Test::RecordProperty("worst_layer_error_of_rho0_g_H", std::to_string(worst));
}

TEST(SphHydrostatic, WrenchEqualsWeightAndMassIsConserved) {
    constexpr double tolerance = 0.005;
    auto cargo = settled();
    const double mass = particles::total_mass(cargo.particles());
    const std::size_t count = cargo.particles().size();
    const double weight = mass * standard_gravity;
    const Wrench w = cargo.advance(0.2, test::at_rest);
    EXPECT_NEAR(w.force.z(), -weight, tolerance * weight);
    EXPECT_NEAR(w.force.x(), 0.0, tolerance * weight);
    EXPECT_NEAR(w.force.y(), 0.0, tolerance * weight);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(w.torque[d], 0.0, tolerance * weight * size.x());
    ::testing::Test::RecordProperty("force_z_over_weight", std::to_string(-w.force.z() / weight));

    // exactly: the same masses summed in the same order, and every particle still inside
    EXPECT_EQ(particles::total_mass(cargo.particles()), mass);
    EXPECT_EQ(cargo.particles().size(), count);
    for (const Vec3& p : cargo.particles().x)
        EXPECT_TRUE((p.cwiseAbs().array() < 0.5 * size.array()).all()) << p.transpose();
}

TEST(SphHydrostatic, FreeSurfaceDoesNotDriftOverHalfASecond) {
    constexpr double tolerance = 0.1 * dx;
    auto cargo = settled();
    const double before = test::top_of_liquid(cargo);
    cargo.advance(0.5, test::at_rest);
    EXPECT_NEAR(test::top_of_liquid(cargo), before, tolerance);
    ::testing::Test::RecordProperty("surface_drift_m",
                                    std::to_string(test::top_of_liquid(cargo) - before));
}

// Long (CTest label validate_long): the same claim over the 10 s.
TEST(SphHydrostaticLong, FreeSurfaceDoesNotDriftOverTenSeconds) {
    constexpr double tolerance = 0.1 * dx;
    auto cargo = settled();
    const double before = test::top_of_liquid(cargo);
    for (int k = 1; k <= 10; ++k) {
        cargo.advance(k, test::at_rest);
        EXPECT_NEAR(test::top_of_liquid(cargo), before, tolerance) << "after " << k << " s";
    }
}

}  // namespace
}  // namespace cargodyn
