// ISO 3888-1 path geometry, the ISO 14792 circle, deviation and curvature, and the gate monitor.
// Reference: lane widths 1.1 b + 0.25, 1.2 b + 0.25, 1.3 b + 0.25 and sections 15/30/25/25/30 m
// (shared/reference/validation-data.md sec. 2d); the circle's deviation is plane geometry
// (distance to the centre minus the radius).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "cargodyn/core/error.hpp"
#include "cargodyn/vehicle/reference_path.hpp"

namespace cargodyn::vehicle {
namespace {

TEST(ReferencePath, Iso3888GatesFollowVehicleWidth) {
    const double b = 2.5;
    const ReferencePath p = ReferencePath::iso3888_1(b, 10.0);
    ASSERT_EQ(p.lanes().size(), 3u);
    EXPECT_DOUBLE_EQ(p.lanes()[0].width, 1.1 * b + 0.25);
    EXPECT_DOUBLE_EQ(p.lanes()[1].width, 1.2 * b + 0.25);
    EXPECT_DOUBLE_EQ(p.lanes()[2].width, 1.3 * b + 0.25);
    EXPECT_DOUBLE_EQ(p.lanes()[0].start, 10.0);
    EXPECT_DOUBLE_EQ(p.lanes()[1].start, 55.0);
    EXPECT_DOUBLE_EQ(p.lanes()[2].end, 135.0);
    // left cone lines 3.5 m apart
    const double left_entry = p.lanes()[0].centre + 0.5 * p.lanes()[0].width;
    const double left_offset = p.lanes()[1].centre + 0.5 * p.lanes()[1].width;
    EXPECT_NEAR(left_offset - left_entry, 3.5, 1e-12);
    EXPECT_DOUBLE_EQ(p.lateral_position(60.0), p.lanes()[1].centre);
    EXPECT_DOUBLE_EQ(p.lateral_position(0.0), 0.0);
}

TEST(ReferencePath, SlopeIsTheDerivativeOfPosition) {
    const ReferencePath p = ReferencePath::iso3888_1(2.5, 0.0);
    for (double x = -5.0; x < 130.0; x += 1.3) {
        const double h = 1e-5;
        const double numeric = (p.lateral_position(x + h) - p.lateral_position(x - h)) / (2 * h);
        EXPECT_NEAR(p.slope(x), numeric, 1e-6) << "x = " << x;
    }
}

TEST(ReferencePath, DeviationOfAYOfXPathIsLateralPositionMinusY) {
    // bit for bit: the driver's numbers on the existing paths must not change
    const ReferencePath lane_change = ReferencePath::iso3888_1(2.5, 10.0);
    const ReferencePath straight = ReferencePath::straight(200.0);
    for (const ReferencePath* p : {&lane_change, &straight}) {
        EXPECT_FALSE(p->is_circle());
        EXPECT_FALSE(p->circle_geometry().has_value());
        for (double x = -20.0; x < 160.0; x += 0.77)
            for (double y : {-3.1, -0.4, 0.0, 1.3, 4.9}) {
                const Vec3 point(x, y, 1.7);
                EXPECT_EQ(p->deviation(point), p->lateral_position(x) - y) << x << ", " << y;
            }
    }
}

TEST(ReferencePath, CurvatureOfAYOfXPathIsThatOfTheCentreLine) {
    // kappa = y'' / (1 + y'^2)^(3/2), y'' by central differences of lateral_position
    const ReferencePath p = ReferencePath::iso3888_1(2.5, 0.0);
    for (double x = -5.0; x < 130.0; x += 1.3) {
        const double h = 1e-3;
        const double second = (p.lateral_position(x + h) - 2.0 * p.lateral_position(x) +
                               p.lateral_position(x - h)) / (h * h);
        const double expected = second / std::pow(1.0 + p.slope(x) * p.slope(x), 1.5);
        EXPECT_NEAR(p.curvature_at(Vec3(x, 0.3, 0.0)), expected, 1e-6) << "x = " << x;
    }
    EXPECT_EQ(ReferencePath::straight(100.0).curvature_at(Vec3(50.0, 1.0, 0.0)), 0.0);
}

TEST(ReferencePath, CircleIsTangentToXAtTheStartAndTurnsLeft) {
    const Vec3 start(3.0, -2.0, 0.7);
    const ReferencePath p = ReferencePath::circle(start, 100.0);
    ASSERT_TRUE(p.is_circle());
    ASSERT_TRUE(p.circle_geometry().has_value());
    EXPECT_EQ(p.circle_geometry()->centre, Vec3(3.0, 98.0, 0.0));
    EXPECT_EQ(p.circle_geometry()->radius, 100.0);
    EXPECT_EQ(p.curvature_at(Vec3(50.0, 20.0, 0.0)), 1.0 / 100.0);
    EXPECT_TRUE(p.lanes().empty());
    EXPECT_EQ(p.end(), std::numeric_limits<double>::infinity());
    // not a function y(x)
    EXPECT_THROW(p.lateral_position(3.0), std::logic_error);
    EXPECT_THROW(p.slope(3.0), std::logic_error);
    EXPECT_THROW(ReferencePath::circle(start, 0.0), ScenarioError);
    EXPECT_THROW(ReferencePath::circle(start, -5.0), ScenarioError);
}

TEST(ReferencePath, CircleDeviationIsDistanceToCentreMinusRadius) {
    const Vec3 start(3.0, -2.0, 0.0);
    const double radius = 100.0;
    const ReferencePath p = ReferencePath::circle(start, radius);
    const Vec3 centre(3.0, 98.0, 0.0);
    // on the circle (z ignored)
    EXPECT_EQ(p.deviation(start), 0.0);
    EXPECT_EQ(p.deviation(start + Vec3(0.0, 0.0, 50.0)), 0.0);
    EXPECT_NEAR(p.deviation(centre + Vec3(0.0, radius, 0.0)), 0.0, 1e-12);
    EXPECT_NEAR(p.deviation(centre + radius * Vec3(std::cos(2.0), std::sin(2.0), 0.0)), 0.0, 1e-12);
    // inside: the path lies to the right of a vehicle driving counter-clockwise
    EXPECT_EQ(p.deviation(centre), -radius);
    EXPECT_EQ(p.deviation(start + Vec3(0.0, 10.0, 0.0)), -10.0);
    EXPECT_NEAR(p.deviation(centre + 30.0 * Vec3(std::cos(-0.7), std::sin(-0.7), 0.0)), -70.0,
                1e-12);
    // outside: to the left
    EXPECT_EQ(p.deviation(start - Vec3(0.0, 5.0, 0.0)), 5.0);
    EXPECT_NEAR(p.deviation(centre + 120.0 * Vec3(std::cos(0.8), std::sin(0.8), 0.0)), 20.0, 1e-12);
}

/// Drives a point at speed v with yaw rate v kappa (kappa: the path's curvature at the point),
/// from a position and heading, by RK4 with step dt over [0, duration]; returns the largest
/// |deviation| on the way. A point moving along the path keeps a deviation of zero.
double largest_deviation_of_kinematic_point(const ReferencePath& path, const Vec3& start,
                                            double heading, double speed, double duration,
                                            double dt) {
    std::array<double, 3> state{start.x(), start.y(), heading};  // x, y, yaw
    const auto rate = [&](const std::array<double, 3>& s) {
        return std::array<double, 3>{speed * std::cos(s[2]), speed * std::sin(s[2]),
                                     speed * path.curvature_at(Vec3(s[0], s[1], 0.0))};
    };
    const auto add = [](const std::array<double, 3>& a, const std::array<double, 3>& b, double f) {
        return std::array<double, 3>{a[0] + f * b[0], a[1] + f * b[1], a[2] + f * b[2]};
    };
    double largest = 0.0;
    for (double t = 0.0; t < duration; t += dt) {
        const auto k1 = rate(state);
        const auto k2 = rate(add(state, k1, 0.5 * dt));
        const auto k3 = rate(add(state, k2, 0.5 * dt));
        const auto k4 = rate(add(state, k3, dt));
        for (int i = 0; i < 3; ++i)
            state[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        largest = std::max(largest, std::abs(path.deviation(Vec3(state[0], state[1], 0.0))));
    }
    return largest;
}

TEST(ReferencePath, PointMovingOnTheCircleHasZeroDeviation) {
    // one and a half laps counter-clockwise at 20 m/s from the start, heading +x; RK4 error at
    // dt = 0.01 s is far below the 1e-9 m tolerance, a wrong sign or centre gives metres
    const Vec3 start(3.0, -2.0, 0.0);
    const double radius = 100.0;
    const ReferencePath p = ReferencePath::circle(start, radius);
    const double lap = 2.0 * std::numbers::pi * radius / 20.0;
    EXPECT_LT(largest_deviation_of_kinematic_point(p, start, 0.0, 20.0, 1.5 * lap, 0.01), 1e-9);
    // the check can fail: started the wrong way round (heading -x, still turning left), the
    // point leaves the circle within seconds
    EXPECT_GT(largest_deviation_of_kinematic_point(p, start, std::numbers::pi, 20.0, 5.0, 0.01),
              1.0);
}

TEST(ReferencePath, PointSteeredByTheCurvatureFollowsTheLaneChange) {
    // the same kinematic check for y(x): the half-cosine blends bend the point along y(x). The
    // curvature jumps by up to 0.0185 1/m at the knots, where RK4 is first order: a heading error
    // of at most v dt jump = 2.8e-5 rad per knot at dt = 1e-4 s, 3.5e-3 m after the 125 m to the
    // end (measured 6e-4 m; 0.1 m at dt = 1e-2 s)
    const ReferencePath p = ReferencePath::iso3888_1(2.5, 10.0);
    EXPECT_LT(largest_deviation_of_kinematic_point(p, Vec3(0.0, 0.0, 0.0), 0.0, 15.0, 10.0, 1e-4),
              3.5e-3);
    // the check can fail: 0.02 rad off at the start, the point is metres off by the end
    EXPECT_GT(largest_deviation_of_kinematic_point(p, Vec3(0.0, 0.0, 0.0), 0.02, 15.0, 10.0, 1e-4),
              1.0);
}

TEST(GateMonitor, ReportsCornerOutsideALane) {
    const ReferencePath p = ReferencePath::iso3888_1(2.5, 0.0);
    GateMonitor m(p);
    m.check({Vec3(5, 1.0, 0), Vec3(5, -1.0, 0), Vec3(1, 1.0, 0), Vec3(1, -1.0, 0)}, 0.1);
    EXPECT_TRUE(m.lanes_hit().empty());
    m.check({Vec3(60, 0.5, 0), Vec3(60, -1.5, 0), Vec3(52, 0.5, 0), Vec3(52, -1.5, 0)}, 2.0);
    ASSERT_EQ(m.lanes_hit().size(), 1u);
    EXPECT_EQ(m.lanes_hit()[0], "offset");
    EXPECT_DOUBLE_EQ(*m.hit_times()[1], 2.0);
}

}  // namespace
}  // namespace cargodyn::vehicle
