// STL reading and writing: round trips, format detection, welding and error messages.
// Reference: 3D Systems STL format; fixtures in tests/data/stl (make_fixtures.py regenerates).
#include "cargodyn/geometry/stl.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/tank_builders.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

namespace cargodyn::geometry {
namespace {

const std::filesystem::path data = std::filesystem::path(CARGODYN_SOURCE_DIR) / "tests/data/stl";

/// Fresh scratch directory per test binary run.
std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("cargodyn_stl_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir / name;
}

std::string io_message(const std::filesystem::path& path) {
    try {
        read_stl(path);
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}

/// Same triangles with the same corner positions (within tolerance) and regions. Vertex order
/// may differ after welding, so corners are compared through the triangles.
void expect_same_mesh(const TriangleMesh& a, const TriangleMesh& b, double tolerance) {
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    ASSERT_EQ(a.vertices.size(), b.vertices.size()) << "welding restored the shared vertices";
    for (std::size_t t = 0; t < a.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const Vec3 pa = a.vertices[a.triangles[t][k]];
            const Vec3 pb = b.vertices[b.triangles[t][k]];
            EXPECT_LE((pa - pb).norm(), tolerance) << "triangle " << t << " corner " << k;
        }
        EXPECT_EQ(region_of(a, t), region_of(b, t)) << "triangle " << t;
    }
}

TEST(Stl, AsciiRoundTripGivesTheSameMesh) {
    // 17 significant digits: exact doubles back
    const TriangleMesh tank = make_cylinder_tank(1.2, 5.0, 3, 0.03, 16);
    const auto path = scratch("round_trip_ascii.stl");
    write_stl(path, tank, StlFormat::ascii);
    const TriangleMesh back = read_stl(path);
    expect_same_mesh(tank, back, 0.0);
    EXPECT_NO_THROW(check_closed_and_oriented(back, path.string()));
}

TEST(Stl, BinaryRoundTripGivesTheSameMeshToSinglePrecision) {
    // float32 coordinates: tolerance 1e-6 m for coordinates below 3 m (2^-22 relative ~ 2.4e-7)
    constexpr double tolerance = 1e-6;
    const TriangleMesh tank = make_box_tank(5.0, 2.0, 1.5, 3, 0.05);
    const auto path = scratch("round_trip_binary.stl");
    write_stl(path, tank, StlFormat::binary);
    const TriangleMesh back = read_stl(path);
    expect_same_mesh(tank, back, tolerance);
    EXPECT_NO_THROW(check_closed_and_oriented(back, path.string()));
}

TEST(Stl, ReadsAsciiFixtureAndWeldsItsCorners) {
    const TriangleMesh cube = read_stl(data / "cube_ascii.stl");
    EXPECT_EQ(cube.triangles.size(), 12u);
    EXPECT_EQ(cube.vertices.size(), 8u);
    EXPECT_TRUE(cube.region.empty());
    EXPECT_NO_THROW(check_closed_and_oriented(cube, "cube_ascii.stl"));
    EXPECT_NEAR(enclosed_volume(cube), 1.0, 1e-12);
}

TEST(Stl, ReadsSeveralSolidsAsRegions) {
    const TriangleMesh tank = read_stl(data / "two_compartments_ascii.stl");
    EXPECT_EQ(region_count(tank), 2);
    EXPECT_EQ(tank.vertices.size(), 16u);
    EXPECT_NO_THROW(check_closed_and_oriented(tank, "two_compartments_ascii.stl"));
}

TEST(Stl, DetectsBinaryWhoseHeaderStartsWithSolid) {
    const TriangleMesh cube = read_stl(data / "cube_binary_solid_header.stl");
    EXPECT_EQ(cube.triangles.size(), 12u);
    EXPECT_EQ(cube.vertices.size(), 8u);
    EXPECT_NO_THROW(check_closed_and_oriented(cube, "cube_binary_solid_header.stl"));
}

TEST(Stl, WeldsNearIdenticalCorners) {
    // corners that differ by 1e-12 m (far below 1e-9 of the 1.7 m diagonal) are one vertex
    const auto path = scratch("near_identical.stl");
    {
        std::ofstream out(path);
        out << "solid s\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
               "   vertex 0 1 0\n  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n"
               "   vertex 1.000000000001 0 0\n   vertex 1 1 1\n   vertex 0 1.000000000001 0\n"
               "  endloop\n endfacet\nendsolid s\n";
    }
    EXPECT_EQ(read_stl(path).vertices.size(), 4u);
}

TEST(Stl, ReportsMissingFile) {
    const std::string message = io_message(data / "no_such_tank.stl");
    EXPECT_NE(message.find("no_such_tank.stl"), std::string::npos) << message;
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST(Stl, ReportsTruncatedBinary) {
    const std::string message = io_message(data / "truncated_binary.stl");
    EXPECT_NE(message.find("truncated_binary.stl"), std::string::npos) << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
    EXPECT_NE(message.find("12 triangles"), std::string::npos) << message;
}

TEST(Stl, ReportsBadAsciiTokenWithLineNumber) {
    const std::string message = io_message(data / "bad_token_ascii.stl");
    EXPECT_NE(message.find("bad_token_ascii.stl':12:"), std::string::npos) << message;
    EXPECT_NE(message.find("expected 'vertex', found 'vertx'"), std::string::npos) << message;
}

TEST(Stl, ReportsBadNumberAndEmptyFile) {
    const auto bad_number = scratch("bad_number.stl");
    {
        std::ofstream out(bad_number);
        out << "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n";
    }
    std::string message = io_message(bad_number);
    EXPECT_NE(message.find(":4: expected a finite number, found 'zero'"), std::string::npos)
        << message;

    const auto empty = scratch("empty.stl");
    { std::ofstream out(empty); }
    message = io_message(empty);
    EXPECT_NE(message.find("0 bytes"), std::string::npos) << message;
}

}  // namespace
}  // namespace cargodyn::geometry
