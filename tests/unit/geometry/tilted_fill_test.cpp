// Liquid centroids in tilted cross-sections (geometry/tilted_fill.hpp): closed forms where the
// liquid is a trapezoid, a triangle or a half disc, a brute-force grid elsewhere, and the
// symmetries every exact answer must have.

#include "cargodyn/geometry/tilted_fill.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "cargodyn/core/error.hpp"

namespace cargodyn::geometry {
namespace {

constexpr double pi = std::numbers::pi;

/// Brute-force oracle, sharing nothing with the library: the centres of an n x n grid of cells
/// over the rectangle (or over the circle's bounding square, those inside the circle); the
/// `fill` share of them lowest along -gravity is the liquid, their mean position its centroid.
SectionPoint grid_centroid(double width, double height, bool circle, double fill, double theta,
                           int n) {
    struct Cell {
        double level, y, z;
    };
    std::vector<Cell> cells;
    cells.reserve(static_cast<std::size_t>(n) * n);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            const double y = width * ((i + 0.5) / n - 0.5), z = height * ((j + 0.5) / n - 0.5);
            if (circle && std::hypot(y, z) > 0.5 * width) continue;
            cells.push_back({-y * std::sin(theta) + z * std::cos(theta), y, z});
        }
    }
    const auto liquid = static_cast<std::ptrdiff_t>(std::llround(fill * cells.size()));
    std::nth_element(cells.begin(), cells.begin() + liquid, cells.end(),
                     [](const Cell& a, const Cell& b) { return a.level < b.level; });
    SectionPoint c;
    for (auto it = cells.begin(); it != cells.begin() + liquid; ++it) {
        c.y += it->y / liquid;
        c.z += it->z / liquid;
    }
    return c;
}

// Reference: level surface, the liquid is the bottom strip of depth f H, centroid (0, -H/2 +
// f H / 2), surface at -H/2 + f H. Tolerance 1e-12 m (bisection to 1e-16, rounding).
TEST(TiltedFill, LevelRectangleIsTheBottomStrip) {
    constexpr double width = 2.2, height = 1.6;
    for (double fill : {0.05, 0.3, 0.5, 0.97}) {
        const LiquidSection s = rectangle_liquid(width, height, fill, 0.0);
        EXPECT_NEAR(s.centroid.y, 0.0, 1e-12) << fill;
        EXPECT_NEAR(s.centroid.z, -0.5 * height + 0.5 * fill * height, 1e-12) << fill;
        EXPECT_NEAR(s.surface_level, -0.5 * height + fill * height, 1e-12) << fill;
    }
}

// Reference: while the surface z = z_0 + y tan(theta) cuts both side walls, the liquid is a
// trapezoid: two wedges of W^2 tan(theta) / 8 move across by 2 W / 3, so integrating over y,
//   y_c = W^2 tan(theta) / (12 h),   z_c = -H/2 + h/2 + W^2 tan^2(theta) / (24 h),   h = f H,
// the metacentric shift of validation-data.md, exact at any such theta. At theta = 1e-3 the
// issue asks 1e-3 relative; the formula holds to rounding, so 1e-9 relative is asked here, also
// at theta = 0.3 and -0.2 (surface still on the side walls).
TEST(TiltedFill, RectangleLateralShiftIsTheMetacentricOne) {
    constexpr double width = 2.2, height = 1.6;
    for (double theta : {1e-3, 0.3, -0.2}) {
        for (double fill : {0.5, 0.7}) {
            const double depth = fill * height, t = std::tan(theta);
            ASSERT_LT(0.5 * width * std::abs(t), std::min(depth, height - depth));
            const LiquidSection s = rectangle_liquid(width, height, fill, theta);
            const double y = width * width * t / (12.0 * depth);
            const double z = -0.5 * height + 0.5 * depth + width * width * t * t / (24.0 * depth);
            EXPECT_NEAR(s.centroid.y, y, 1e-9 * std::abs(y)) << theta << " " << fill;
            EXPECT_NEAR(s.centroid.z, z, 1e-12) << theta << " " << fill;
        }
    }
}

// Reference: at a steep tilt and a small fill the liquid is a right triangle in the corner
// towards gravity, (W/2, -H/2), with legs a along the floor and a tan(theta) up the wall,
// a = sqrt(2 f W H / tan(theta)); its centroid is one third along each leg. Tolerance 1e-12 m.
TEST(TiltedFill, SteepSmallFillIsACornerTriangle) {
    constexpr double width = 2.2, height = 1.6, fill = 0.08, theta = 1.1;
    const double a = std::sqrt(2.0 * fill * width * height / std::tan(theta));
    ASSERT_LT(a, width);
    ASSERT_LT(a * std::tan(theta), height);
    const LiquidSection s = rectangle_liquid(width, height, fill, theta);
    EXPECT_NEAR(s.centroid.y, 0.5 * width - a / 3.0, 1e-12);
    EXPECT_NEAR(s.centroid.z, -0.5 * height + a * std::tan(theta) / 3.0, 1e-12);
}

// Reference: the brute-force grid above (2000 x 2000 cells), for surfaces that cut two adjacent
// sides (the floor and a wall; a wall and the roof) or the floor and the roof. Tolerance: one
// hundredth of a cell (1.1e-5 m); a cell cut by the surface counts whole or not at all, and those
// errors of less than a cell each, spread along the surface, average out to well below a cell
// (the largest error seen is 9e-7 m).
TEST(TiltedFill, SteepRectangleMatchesBruteForceGrid) {
    constexpr double width = 2.2, height = 1.6;
    constexpr int cells = 2000;
    const double tolerance = 0.01 * width / cells;
    struct Case {
        double fill, theta;
    };
    for (const Case c : {Case{0.1, 1.2}, Case{0.9, -1.0}, Case{0.35, 0.9}, Case{0.5, 1.45},
                         Case{0.75, -1.3}}) {
        const LiquidSection s = rectangle_liquid(width, height, c.fill, c.theta);
        const SectionPoint g = grid_centroid(width, height, false, c.fill, c.theta, cells);
        EXPECT_NEAR(s.centroid.y, g.y, tolerance) << c.fill << " " << c.theta;
        EXPECT_NEAR(s.centroid.z, g.z, tolerance) << c.fill << " " << c.theta;
    }
}

// Reference: the liquid at fill f and the gas above it make up the rectangle, whose centroid is
// its centre; the gas is the liquid of fill 1 - f turned through pi about the centre (the
// rectangle is point-symmetric), so f c(f) = (1 - f) c(1 - f) exactly. Area conservation:
// the liquid lies below surface_level, and the grid's share of cells below it is f.
// Tolerance: 1e-12 m on first moments; 1e-5 on the cell share, 40 of the 4e6 cells (the surface
// cuts about 3000 of them, each counted whole or not at all; the share seen is exact).
TEST(TiltedFill, RectangleConservesAreaAndFirstMoment) {
    constexpr double width = 2.2, height = 1.6;
    for (double theta : {-1.4, -0.6, 0.0, 0.25, 1.0}) {
        for (double fill : {0.02, 0.2, 0.45, 0.8}) {
            const SectionPoint a = rectangle_liquid(width, height, fill, theta).centroid;
            const SectionPoint b = rectangle_liquid(width, height, 1.0 - fill, theta).centroid;
            EXPECT_NEAR(fill * a.y, (1.0 - fill) * b.y, 1e-12) << theta << " " << fill;
            EXPECT_NEAR(fill * a.z, (1.0 - fill) * b.z, 1e-12) << theta << " " << fill;
        }
    }
    constexpr int n = 2000;
    for (double theta : {-1.2, 0.4}) {
        const double fill = 0.3;
        const double level = rectangle_liquid(width, height, fill, theta).surface_level;
        long below = 0;
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < n; ++j) {
                const double y = width * ((i + 0.5) / n - 0.5), z = height * ((j + 0.5) / n - 0.5);
                below += -y * std::sin(theta) + z * std::cos(theta) <= level;
            }
        }
        EXPECT_NEAR(static_cast<double>(below) / (static_cast<double>(n) * n), fill, 1e-5) << theta;
    }
}

// Reference: the centroid of a circular segment of central angle phi lies on its axis at
// 4 R sin^3(phi/2) / (3 (phi - sin phi)) from the centre (any table of centroids); half full it
// is the half disc's 4 R / (3 pi). The chord is normal to gravity, so the centroid lies along
// gravity at that distance whatever theta. Tolerance 1e-12 m (bisection to 1e-16, rounding).
TEST(TiltedFill, CircleCentroidIsTheSegmentsAlongGravity) {
    constexpr double radius = 1.1;
    const double half = circle_liquid(radius, 0.5, 0.0).centroid.z;
    EXPECT_NEAR(half, -4.0 * radius / (3.0 * pi), 1e-12);
    for (double fill : {0.01, 0.3, 0.5, 0.85}) {
        const double phi = circular_segment_angle(fill);
        EXPECT_NEAR((phi - std::sin(phi)) / (2.0 * pi), fill, 1e-14);
        const double d = 4.0 * radius * std::pow(std::sin(0.5 * phi), 3) /
                         (3.0 * (phi - std::sin(phi)));
        for (double theta : {-1.5, -0.4, 0.0, 0.7, 1.2, 2.5}) {
            const SectionPoint c = circle_liquid(radius, fill, theta).centroid;
            EXPECT_NEAR(c.y, d * std::sin(theta), 1e-12) << fill << " " << theta;
            EXPECT_NEAR(c.z, -d * std::cos(theta), 1e-12) << fill << " " << theta;
        }
    }
}

// Reference: the brute-force grid over the circle's bounding square (2000 x 2000 cells, the
// ~3.1e6 inside the circle). Tolerance: one tenth of a cell (1.1e-4 m); the grid's own circle is
// rough at the cell scale, so this is looser than for the rectangle (largest error seen 7e-6 m).
TEST(TiltedFill, CircleMatchesBruteForceGrid) {
    constexpr double radius = 1.1;
    constexpr int cells = 2000;
    const double tolerance = 0.1 * 2.0 * radius / cells;
    for (const double fill : {0.2, 0.65}) {
        const double theta = 0.7;
        const SectionPoint c = circle_liquid(radius, fill, theta).centroid;
        const SectionPoint g = grid_centroid(2.0 * radius, 2.0 * radius, true, fill, theta, cells);
        EXPECT_NEAR(c.y, g.y, tolerance) << fill;
        EXPECT_NEAR(c.z, g.z, tolerance) << fill;
    }
}

// Reference: the interfaces' stated domains. Outside them the functions refuse rather than
// answer (an empty or full section has no free surface; theta = pi/2 has none across a box).
TEST(TiltedFill, RejectsFillsAndTiltsOutsideTheDomain) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (double fill : {0.0, 1.0, -0.1, 1.5, nan}) {
        EXPECT_THROW(rectangle_liquid(2.0, 1.0, fill, 0.1), GeometryError) << fill;
        EXPECT_THROW(circle_liquid(1.0, fill, 0.1), GeometryError) << fill;
    }
    EXPECT_THROW(rectangle_liquid(2.0, 1.0, 0.5, 0.5 * pi), GeometryError);
    EXPECT_THROW(rectangle_liquid(2.0, 1.0, 0.5, -0.5 * pi), GeometryError);
    EXPECT_THROW(rectangle_liquid(0.0, 1.0, 0.5, 0.0), GeometryError);
    EXPECT_THROW(circle_liquid(-1.0, 0.5, 0.0), GeometryError);
}

}  // namespace
}  // namespace cargodyn::geometry
