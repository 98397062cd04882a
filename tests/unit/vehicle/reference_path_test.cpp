// ISO 3888-1 path geometry and the gate monitor.
// Reference: lane widths 1.1 b + 0.25, 1.2 b + 0.25, 1.3 b + 0.25 and sections 15/30/25/25/30 m
// (shared/reference/validation-data.md sec. 2d).

#include <gtest/gtest.h>

#include <cmath>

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
