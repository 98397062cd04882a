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
#include "support/measured.hpp"
#include "validation/sph/sph_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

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
    test::record_measuredf("worst layer %.2f %% of ρ₀ g H", 100.0 * worst);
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

    // exactly: the same masses summed in the same order, and every particle still inside
    EXPECT_EQ(particles::total_mass(cargo.particles()), mass);
    EXPECT_EQ(cargo.particles().size(), count);
    for (const Vec3& p : cargo.particles().x)
        EXPECT_TRUE((p.cwiseAbs().array() < 0.5 * size.array()).all()) << p.transpose();
    const bool exact =
        particles::total_mass(cargo.particles()) == mass && cargo.particles().size() == count;
    test::record_measuredf("F_z / W = %.6f; mass and count %s", -w.force.z() / weight,
                           exact ? "exact" : "changed");
}

TEST(SphHydrostatic, FreeSurfaceDoesNotDriftOverHalfASecond) {
    constexpr double tolerance = 0.1 * dx;
    auto cargo = settled();
    const double before = test::top_of_liquid(cargo);
    cargo.advance(0.5, test::at_rest);
    EXPECT_NEAR(test::top_of_liquid(cargo), before, tolerance);
    test::record_measuredf("%+.3f mm", 1e3 * (test::top_of_liquid(cargo) - before));
}

// The figure's data file: CARGODYN_FIGURE_DIR/<name> when that variable is set, else none
// (docs/figures/ is drawn from it by tools/plot_surface_drift.py).
std::ofstream figure_csv(const char* name) {
    const char* dir = std::getenv("CARGODYN_FIGURE_DIR");
    if (!dir || !*dir) return {};
    std::ofstream out(std::filesystem::path(dir) / name);
    if (!out) ADD_FAILURE() << "cannot write " << name << " in CARGODYN_FIGURE_DIR " << dir;
    return out;
}

// Long (CTest label validate_long): the same claim over the 10 s, held at every 0.05 s.
// Measured (18 December, 9fa95e0): largest drift -0.39 mm, at 10 s; flat to 6.5 s, then sinking
// at about 0.1 mm/s (docs/figures/hydrostatic_surface_drift.png).
TEST(SphHydrostaticLong, FreeSurfaceDoesNotDriftOverTenSeconds) {
    constexpr double tolerance = 0.1 * dx;
    constexpr double sample = 0.05;  // [s]
    auto cargo = settled();
    const double before = test::top_of_liquid(cargo);
    std::ofstream csv = figure_csv("hydrostatic_surface_drift.csv");
    if (csv.is_open()) csv << "time [s],highest particle centre minus start [mm]\n";
    double worst = 0.0, worst_time = 0.0;
    for (int k = 1; k <= 200; ++k) {
        cargo.advance(k * sample, test::at_rest);
        const double drift = test::top_of_liquid(cargo) - before;
        if (csv.is_open()) csv << k * sample << ',' << 1e3 * drift << '\n';
        if (std::abs(drift) > std::abs(worst)) worst = drift, worst_time = k * sample;
    }
    EXPECT_LT(std::abs(worst), tolerance) << "at " << worst_time << " s";
    test::record_measuredf("largest drift %+.3f mm (at %.2f s), %+.3f mm at 10 s", 1e3 * worst,
                           worst_time, 1e3 * (test::top_of_liquid(cargo) - before));
}

}  // namespace
}  // namespace cargodyn
