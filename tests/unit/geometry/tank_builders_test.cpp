// Box and cylinder tanks: closed, outward, and enclosing the analytic volume.
// Reference: V_box = N l W H, V_cylinder = N pi r^2 l with l = (L - (N-1) t) / N.
// Tolerance: 0.1 % as required of the builders; the construction is exact to round-off, so a
// relative 1e-12 is checked as well.
#include "cargodyn/geometry/tank_builders.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/compartment.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace cargodyn::geometry {
namespace {

constexpr double volume_tolerance = 1e-3;     // relative, the requirement
constexpr double roundoff_tolerance = 1e-12;  // relative, what the construction achieves

TEST(BoxTank, IsClosedOutwardWithAnalyticVolume) {
    constexpr double length = 6.0, width = 2.4, height = 1.8, baffle = 0.05;
    for (int n : {1, 2, 3}) {
        const TriangleMesh tank = make_box_tank(length, width, height, n, baffle);
        EXPECT_NO_THROW(check_closed_and_oriented(tank, "box"));
        EXPECT_EQ(region_count(tank), n);
        const double interior = (length - (n - 1) * baffle) / n;
        const double expected = n * interior * width * height;
        EXPECT_NEAR(enclosed_volume(tank) / expected, 1.0, volume_tolerance);
        EXPECT_NEAR(enclosed_volume(tank) / expected, 1.0, roundoff_tolerance) << n;

        const auto parts = compartments(tank);
        ASSERT_EQ(static_cast<int>(parts.size()), n);
        for (int k = 0; k < n; ++k) {
            const double x0 = -0.5 * length + k * (interior + baffle);
            EXPECT_NEAR(parts[k].min.x(), x0, 1e-12);
            EXPECT_NEAR(parts[k].max.x(), x0 + interior, 1e-12);
            EXPECT_NEAR(parts[k].min.y(), -0.5 * width, 1e-12);
            EXPECT_NEAR(parts[k].max.z(), 0.5 * height, 1e-12);
            EXPECT_NEAR(parts[k].volume, interior * width * height, 1e-12);
            EXPECT_NEAR(parts[k].centroid.x(), x0 + 0.5 * interior, 1e-12);
        }
        // centred on the origin
        EXPECT_NEAR(parts.front().min.x(), -parts.back().max.x(), 1e-12);
    }
}

TEST(CylinderTank, IsClosedOutwardWithAnalyticVolume) {
    constexpr double radius = 1.1, length = 8.0, baffle = 0.04;
    for (int segments : {8, 48}) {
        for (int n : {1, 2, 3}) {
            const TriangleMesh tank = make_cylinder_tank(radius, length, n, baffle, segments);
            EXPECT_NO_THROW(check_closed_and_oriented(tank, "cylinder"));
            EXPECT_EQ(region_count(tank), n);
            const double interior = (length - (n - 1) * baffle) / n;
            const double expected = n * std::numbers::pi * radius * radius * interior;
            EXPECT_NEAR(enclosed_volume(tank) / expected, 1.0, volume_tolerance);
            EXPECT_NEAR(enclosed_volume(tank) / expected, 1.0, roundoff_tolerance)
                << n << " compartments, " << segments << " segments";
            for (const Compartment& c : compartments(tank)) {
                EXPECT_NEAR(c.centroid.y(), 0.0, 1e-12);
                EXPECT_NEAR(c.centroid.z(), 0.0, 1e-12);
            }
        }
    }
}

TEST(CylinderTank, PolygonKeepsTheCircleArea) {
    // n R^2 sin(2 pi / n) / 2 = pi r^2, and R -> r as n grows (R/r - 1 ~ (2 pi / n)^2 / 12).
    for (int n : {3, 6, 64, 1024}) {
        const double r = equal_area_circumradius(1.0, n);
        EXPECT_NEAR(0.5 * n * r * r * std::sin(2.0 * std::numbers::pi / n), std::numbers::pi,
                    1e-12);
        EXPECT_GT(r, 1.0);
    }
    EXPECT_NEAR(equal_area_circumradius(1.0, 1024), 1.0, 1e-5);
}

TEST(CylinderTank, HasAFlatBottomSymmetricInWidth) {
    const TriangleMesh tank = make_cylinder_tank(1.0, 2.0, 1, 0.0, 16);
    const auto parts = compartments(tank);
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_NEAR(parts[0].min.y(), -parts[0].max.y(), 1e-12);
    // flat side at the bottom: the lowest z is the apothem R cos(pi / n)
    const double apothem = equal_area_circumradius(1.0, 16) * std::cos(std::numbers::pi / 16);
    EXPECT_NEAR(parts[0].min.z(), -apothem, 1e-12);
}

TEST(TankBuilders, RejectInvalidDimensions) {
    EXPECT_THROW(make_box_tank(1.0, 1.0, 1.0, 0, 0.0), GeometryError);
    EXPECT_THROW(make_box_tank(-1.0, 1.0, 1.0, 1, 0.0), GeometryError);
    EXPECT_THROW(make_box_tank(1.0, 1.0, 1.0, 3, 0.5), GeometryError);
    EXPECT_THROW(make_box_tank(1.0, 0.0, 1.0, 1, 0.0), GeometryError);
    EXPECT_THROW(make_cylinder_tank(1.0, 1.0, 1, 0.0, 2), GeometryError);
    EXPECT_THROW(make_cylinder_tank(0.0, 1.0, 1, 0.0, 8), GeometryError);
}

}  // namespace
}  // namespace cargodyn::geometry
