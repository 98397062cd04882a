// The packing of a bed: the solid-fraction measure against lattices whose solid fraction is
// exact, and the poured fill against the solid fraction it was asked for.
// References: simple cubic packing pi/6 = 0.5236, face-centred cubic pi/(3 sqrt 2) = 0.7405
// (Conway & Sloane, Sphere Packings, Lattices and Groups, 1999, ch. 1); random packings of
// frictional spheres between about 0.55 (random loose, high friction) and 0.64 (random close,
// frictionless) (Silbert, Soft Matter 6 (2010) 2918; Song, Wang & Makse, Nature 453 (2008) 629).
#include "cargodyn/cargo/packing.hpp"
#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/tank_builders.hpp"
#include "support/dem_scene.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cargodyn {
namespace {

/// Spheres of radius r on a cubic lattice of constant a (with the given basis, in units of a)
/// filling the box [-L/2, L/2]^2 x [-H/2, H/2] up to `level` above its floor.
particles::ParticleSet lattice(double r, double a, std::initializer_list<Vec3> basis, double L, double H,
                               double level) {
    particles::ParticleSet set;
    const int n = static_cast<int>(std::floor((L - 2 * r) / a));
    for (int k = 0; a * k + r < level; ++k)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i)
                for (const Vec3& b : basis) {
                    const Vec3 p = Vec3(-L / 2 + r, -L / 2 + r, -H / 2 + r) + a * (Vec3(i, j, k) + b);
                    if ((p.head<2>().array().abs() > L / 2 - r).any() || p.z() + r > -H / 2 + level) continue;
                    set.add(p, r, 2500.0);
                }
    return set;
}

TEST(Packing, MeasuresTheSolidFractionOfExactLattices) {
    const double r = 0.02, L = 0.6, H = 0.6;
    const auto tank = geometry::make_box_tank(L, L, H, 1, 0.0);
    // sample spacing r/5: the stratified estimate's error is well under 0.5 % of the fraction
    const auto cubic = lattice(r, 2 * r, {Vec3::Zero()}, L, H, 0.5);
    const auto sc = cargo::measure_packing(tank, cubic, 0.0, r / 5);
    const double a = 2 * std::sqrt(2.0) * r;  // touching neighbours
    const auto fcc = lattice(r, a, {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}}, L, H, 0.5);
    const auto dense = cargo::measure_packing(tank, fcc, 0.0, r / 5);
    test::record_measuredf("simple cubic %.4f (pi/6 = %.4f), face-centred cubic %.4f (%.4f), sampled %.4f / %.4f m^3",
                           sc.solid_fraction, std::numbers::pi / 6, dense.solid_fraction,
                           std::numbers::pi / (3 * std::sqrt(2.0)), sc.sampled_volume, dense.sampled_volume);
    EXPECT_NEAR(sc.solid_fraction, std::numbers::pi / 6, 0.005 * std::numbers::pi / 6);
    EXPECT_NEAR(dense.solid_fraction, std::numbers::pi / (3 * std::sqrt(2.0)), 0.005 * 0.7405);
    // the interior lies margin (4 r) inside the walls and below the surface (the top spheres' tops)
    double top = -H / 2;
    for (const Vec3& x : cubic.x) top = std::max(top, x.z() + r);
    EXPECT_NEAR(sc.sampled_volume, (L - 8 * r) * (L - 8 * r) * (top + H / 2 - 8 * r), 0.01 * sc.sampled_volume);
}

TEST(Packing, AnEmptyTankHasNoInterior) {
    const auto tank = geometry::make_box_tank(0.5, 0.5, 0.5, 1, 0.0);
    particles::ParticleSet none;
    const auto m = cargo::measure_packing(tank, none);
    test::record_measuredf("no spheres: %zu interior samples, solid fraction %.1f", m.samples, m.solid_fraction);
    EXPECT_EQ(m.samples, 0u);
}

/// The bed of the poured-fill tests: 2 cm spheres in a 0.5 m box filled to 60 % of its height.
struct SmallBed {
    geometry::TriangleMesh tank = geometry::make_box_tank(0.5, 0.5, 0.6, 1, 0.0);
    cargo::FillSpec fill;
    dem::DemConfig config;
    double dt = 0.0;
    cargo::SettlingParams settling;
    SmallBed() {
        fill.radius = 0.02;
        fill.density = 2500.0;
        fill.fill_fraction = 0.6;
        dem::Material m;  // E 5 MPa, e 0.5, mu 0.5
        config = test::config_for(m, "hertz_mindlin");
        dt = dem::stable_time_step(config, fill.radius, 0.1);
        settling.max_time = 4.0;
    }
};

TEST(Packing, ThePouredBedHasTheStatedSolidFraction) {
    SmallBed bed;
    for (const double wanted : {0.60, 0.64}) {
        cargo::PourSpec spec;
        spec.solid_fraction = wanted;
        const auto poured = cargo::pour_to_solid_fraction(bed.tank, bed.fill, bed.config, bed.dt, bed.settling, spec);
        const double phi = cargo::measure_packing(bed.tank, poured.particles).solid_fraction;
        test::record_measuredf("wanted %.3f: %.4f at fill friction %.3f after %zu attempts, %zu spheres", wanted, phi,
                               poured.fill_friction, poured.attempts.size(), poured.particles.size());
        EXPECT_NEAR(phi, wanted, spec.tolerance);
        // the fill fraction is the bed's height at that packing: the count follows from it
        const double sphere = 4.0 / 3.0 * std::numbers::pi * std::pow(bed.fill.radius, 3);
        EXPECT_NEAR(static_cast<double>(poured.particles.size()), wanted * 0.5 * 0.5 * 0.36 / sphere,
                    0.01 * poured.particles.size());
        // at rest: every sphere in the tank, below the level the fill asked for plus a layer
        for (const Vec3& x : poured.particles.x) EXPECT_LT(x.z(), -0.3 + 0.36 + 0.06);
    }
}

TEST(Packing, ALooserBedThanTheFrictionHoldsIsRefusedWithTheRangeReached) {
    SmallBed bed;
    cargo::PourSpec spec;
    spec.solid_fraction = 0.52;  // below random loose packing: no fill friction holds it
    try {
        (void)cargo::pour_to_solid_fraction(bed.tank, bed.fill, bed.config, bed.dt, bed.settling, spec);
        FAIL() << "expected SimulationError";
    } catch (const SimulationError& e) {
        test::record_measuredf("%s", e.what());
        EXPECT_NE(std::string(e.what()).find("the loosest poured bed"), std::string::npos) << e.what();
    }
}

TEST(Packing, AFillThatCannotFitIsRefused) {
    SmallBed bed;
    bed.fill.fill_fraction.reset();
    bed.fill.mass = 2500.0 * 0.5 * 0.5 * 0.6;  // solid all through: no packing holds it
    try {
        (void)cargo::pour(bed.tank, bed.fill, cargo::poured_counts(bed.tank, bed.fill, 0.6), bed.config, bed.dt,
                          bed.settling, 0.5);
        FAIL() << "expected GeometryError";
    } catch (const GeometryError& e) {
        test::record_measuredf("%s", e.what());
        EXPECT_NE(std::string(e.what()).find("does not fit"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace cargodyn
