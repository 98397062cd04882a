// Point-in-mesh test: analytic inside/outside of boxes and cylinders, lattice points on the
// planes of face diagonals and vertices (the degenerate rays), and compartments.
// Reference: exact geometry of the builders; points within 1e-9 m of a wall are not sampled.
#include "cargodyn/geometry/point_in_mesh.hpp"

#include "cargodyn/geometry/tank_builders.hpp"

#include <gtest/gtest.h>

#include "unit/geometry/mesh_fixtures.hpp"
#include <cmath>
#include <random>

namespace cargodyn::geometry {
namespace {

TEST(PointInMesh, LatticeInBoxTankMatchesAnalyticCompartments) {
    // lattice of step 0.05 m through a 2 x 1 x 1 box tank of 3 compartments: many lattice lines
    // run exactly through face diagonals, edges and vertices of the end caps
    constexpr double length = 2.0, baffle = 0.1;
    const TriangleMesh tank = make_box_tank(length, 1.0, 1.0, 3, baffle);
    const PointInMesh test(tank);
    const double interior = (length - 2 * baffle) / 3;
    int inside_count = 0;
    for (int i = -24; i <= 24; ++i)
        for (int j = -12; j <= 12; ++j)
            for (int k = -12; k <= 12; ++k) {
                const Vec3 p(0.05 * i + 0.0123, 0.05 * j, 0.05 * k);
                int expected = -1;
                for (int c = 0; c < 3; ++c) {
                    const double x0 = -0.5 * length + c * (interior + baffle);
                    if (p.x() > x0 && p.x() < x0 + interior && std::abs(p.y()) < 0.5 &&
                        std::abs(p.z()) < 0.5)
                        expected = c;
                }
                if (std::abs(std::abs(p.y()) - 0.5) < 1e-9 ||
                    std::abs(std::abs(p.z()) - 0.5) < 1e-9)
                    continue;  // on a wall
                ASSERT_EQ(test.region_containing(p), expected) << p.transpose();
                inside_count += expected >= 0;
            }
    EXPECT_GT(inside_count, 1000);
}

TEST(PointInMesh, RandomPointsInCylinderMatchPolygon) {
    // inside the equal-area polygon: |(y, z)| below the apothem is inside, above the
    // circumradius outside; points between are skipped (polygon boundary)
    constexpr int segments = 32;
    const TriangleMesh tank = make_cylinder_tank(1.0, 4.0, 2, 0.2, segments);
    const PointInMesh test(tank);
    const double circumradius = equal_area_circumradius(1.0, segments);
    const double apothem = circumradius * std::cos(M_PI / segments);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.3, 1.3), ux(-2.2, 2.2);
    int checked = 0;
    for (int n = 0; n < 20000; ++n) {
        const Vec3 p(ux(rng), u(rng), u(rng));
        const double rho = std::hypot(p.y(), p.z());
        if (rho > apothem && rho < circumradius) continue;
        if (std::abs(std::abs(p.x()) - 2.0) < 1e-9 || std::abs(p.x() - 0.1) < 1e-9 ||
            std::abs(p.x() + 0.1) < 1e-9)
            continue;
        int expected = -1;
        if (rho < apothem && p.x() > -2.0 && p.x() < -0.1) expected = 0;
        if (rho < apothem && p.x() > 0.1 && p.x() < 2.0) expected = 1;
        ASSERT_EQ(test.region_containing(p), expected) << p.transpose();
        ++checked;
    }
    EXPECT_GT(checked, 15000);
}

TEST(PointInMesh, AxisPointsThroughFanCentresAreInside) {
    // rays along the axis hit the cap fans exactly at their shared centre vertex
    const TriangleMesh tank = make_cylinder_tank(0.5, 2.0, 1, 0.0, 12);
    const PointInMesh test(tank);
    for (double x : {-0.9, 0.0, 0.7}) {
        EXPECT_TRUE(test.contains(Vec3(x, 0.0, 0.0)));
        EXPECT_EQ(test.winding_number(Vec3(x, 0.0, 0.0), 0), 1);
    }
    EXPECT_FALSE(test.contains(Vec3(-1.5, 0.0, 0.0)));
    EXPECT_FALSE(test.contains(Vec3(1.5, 0.0, 0.0)));
}

TEST(PointInMesh, LPrismInnerCornerIsOutside) {
    const PointInMesh test(test::make_l_prism(1.0));
    EXPECT_TRUE(test.contains(Vec3(0.5, 0.5, 0.5)));
    EXPECT_TRUE(test.contains(Vec3(1.5, 0.5, 0.5)));
    EXPECT_TRUE(test.contains(Vec3(0.5, 1.5, 0.5)));
    EXPECT_FALSE(test.contains(Vec3(1.5, 1.5, 0.5)));
    // through the reflex vertical edge's line and the cap vertices
    EXPECT_TRUE(test.contains(Vec3(0.5, 1.0, 0.5)));
    EXPECT_FALSE(test.contains(Vec3(1.5, 1.0, 1.5)));
    EXPECT_TRUE(test.contains(Vec3(0.25, 1.0, 0.25)));
}

}  // namespace
}  // namespace cargodyn::geometry
