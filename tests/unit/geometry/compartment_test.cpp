// Compartment bounds, volumes and centroids, region by region.
// Reference: exact geometry of the builders (tolerance 1e-12, round-off).
#include "cargodyn/geometry/compartment.hpp"

#include "cargodyn/geometry/tank_builders.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cargodyn::geometry {
namespace {

constexpr double tolerance = 1e-12;

TEST(Compartments, CylinderCompartmentsHaveThePolygonBoundsAndEqualVolumes) {
    constexpr double radius = 0.9, length = 6.0, baffle = 0.03;
    constexpr int segments = 20, n = 3;
    const TriangleMesh tank = make_cylinder_tank(radius, length, n, baffle, segments);
    const auto parts = compartments(tank);
    ASSERT_EQ(parts.size(), 3u);
    const double interior = (length - (n - 1) * baffle) / n;
    const double circumradius = equal_area_circumradius(radius, segments);
    for (int k = 0; k < n; ++k) {
        EXPECT_EQ(parts[k].region, k);
        EXPECT_NEAR(parts[k].max.x() - parts[k].min.x(), interior, tolerance);
        EXPECT_NEAR(parts[k].min.z(), -circumradius * std::cos(std::numbers::pi / segments),
                    tolerance);
        EXPECT_LE(parts[k].max.y(), circumradius + tolerance);
        EXPECT_NEAR(parts[k].volume, std::numbers::pi * radius * radius * interior,
                    1e-12 * parts[k].volume);
        EXPECT_NEAR(parts[k].centroid.x(), 0.5 * (parts[k].min.x() + parts[k].max.x()), tolerance);
    }
    // the baffle is the gap between neighbours
    EXPECT_NEAR(parts[1].min.x() - parts[0].max.x(), baffle, tolerance);
    EXPECT_NEAR(parts[2].min.x() - parts[1].max.x(), baffle, tolerance);
}

TEST(Compartments, EmptyMeshHasNone) { EXPECT_TRUE(compartments(TriangleMesh{}).empty()); }

}  // namespace
}  // namespace cargodyn::geometry
