// TriangleMesh integrals and the closed-and-oriented check.
// Reference: divergence theorem (volume of a unit box = 1, centroid at its centre).
#include "cargodyn/geometry/triangle_mesh.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/tank_builders.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "unit/geometry/mesh_fixtures.hpp"
#include <utility>

namespace cargodyn::geometry {
namespace {

/// Message of the GeometryError thrown by check_closed_and_oriented, or "" if none.
std::string check_message(const TriangleMesh& mesh) {
    try {
        check_closed_and_oriented(mesh, "test_box");
    } catch (const GeometryError& e) {
        return e.what();
    }
    return "";
}

TEST(TriangleMesh, VolumeAndCentroidOfABoxAreExact) {
    // Reference: box volume = product of edges, centroid = centre; tolerance 1e-12, round-off.
    constexpr double tolerance = 1e-12;
    TriangleMesh box = test::make_fine_box(Vec3(1, 2, 3), Vec3(2, 4, 6), 3, 1);
    EXPECT_NEAR(enclosed_volume(box), 1.0 * 2.0 * 3.0, tolerance);
    EXPECT_LT((volume_centroid(box) - Vec3(1.5, 3.0, 4.5)).norm(), tolerance);
}

TEST(TriangleMesh, AcceptsAClosedOutwardBox) {
    EXPECT_EQ(check_message(test::make_fine_box(Vec3::Zero(), Vec3::Ones(), 4, 3)), "");
    EXPECT_EQ(check_message(test::make_l_prism(1.0)), "");
}

TEST(TriangleMesh, RejectsABoxWithOneTriangleRemoved) {
    TriangleMesh box = make_box_tank(2.0, 1.0, 1.0, 1, 0.0);
    const auto removed = box.triangles[5];
    box.triangles.erase(box.triangles.begin() + 5);
    box.region.erase(box.region.begin() + 5);
    const std::string message = check_message(box);
    EXPECT_NE(message.find("not closed"), std::string::npos) << message;
    EXPECT_NE(message.find("used by 1 triangle"), std::string::npos) << message;
    EXPECT_NE(message.find("test_box"), std::string::npos) << message;
    // the edge is one of the removed triangle's, named with its two vertices' coordinates
    int named = 0;
    for (auto v : removed) {
        const Vec3& p = box.vertices[v];
        named += message.find(fmt::format("vertex {} ({}, {}, {})", v, p.x(), p.y(), p.z())) !=
                 std::string::npos;
    }
    EXPECT_EQ(named, 2) << message;
}

TEST(TriangleMesh, RejectsABoxWithOneTriangleFlipped) {
    TriangleMesh box = make_box_tank(2.0, 1.0, 1.0, 1, 0.0);
    std::swap(box.triangles[7][1], box.triangles[7][2]);
    const std::string message = check_message(box);
    EXPECT_NE(message.find("not consistently oriented"), std::string::npos) << message;
    EXPECT_NE(message.find("same direction"), std::string::npos) << message;
    EXPECT_NE(message.find(" and 7;"), std::string::npos) << message;  // names the flipped one
}

TEST(TriangleMesh, RejectsAnInsideOutBox) {
    TriangleMesh box = make_box_tank(2.0, 1.0, 1.0, 1, 0.0);
    for (auto& t : box.triangles) std::swap(t[1], t[2]);
    const std::string message = check_message(box);
    EXPECT_NE(message.find("normals point inward"), std::string::npos) << message;
}

TEST(TriangleMesh, RejectsADegenerateTriangle) {
    TriangleMesh box = make_box_tank(2.0, 1.0, 1.0, 1, 0.0);
    box.triangles.push_back({0, 1, 1});
    box.region.push_back(0);
    const std::string message = check_message(box);
    EXPECT_NE(message.find("degenerate"), std::string::npos) << message;
}

TEST(TriangleMesh, RejectsOneInsideOutCompartmentAmongGoodOnes) {
    TriangleMesh tank = make_box_tank(3.0, 1.0, 1.0, 3, 0.1);
    for (std::size_t t = 0; t < tank.triangles.size(); ++t)
        if (tank.region[t] == 1) std::swap(tank.triangles[t][1], tank.triangles[t][2]);
    const std::string message = check_message(tank);
    EXPECT_NE(message.find("region 1"), std::string::npos) << message;
    EXPECT_NE(message.find("normals point inward"), std::string::npos) << message;
}

TEST(TriangleMesh, MergeAndTranslateKeepVolumeAndRegions) {
    constexpr double tolerance = 1e-12;
    TriangleMesh a = test::make_fine_box(Vec3::Zero(), Vec3::Ones(), 2, 1, 0);
    TriangleMesh b = test::make_fine_box(Vec3::Zero(), Vec3::Ones(), 2, 2, 1);
    translate(b, Vec3(3, 0, 0));
    merge(a, b);
    EXPECT_NEAR(enclosed_volume(a), 2.0, tolerance);
    EXPECT_EQ(region_count(a), 2);
    EXPECT_EQ(a.region.size(), a.triangles.size());
    EXPECT_EQ(check_message(a), "");
    const BoundingBox box = bounding_box(a);
    EXPECT_LT((box.max - Vec3(4, 1, 1)).norm(), tolerance);
    EXPECT_NEAR(enclosed_volume(extract_region(a, 1)), 1.0, tolerance);
}

}  // namespace
}  // namespace cargodyn::geometry
