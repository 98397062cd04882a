// ISO 3888-1 double lane change of the 18 t truck with rigid cargo, steered by the PID driver.
// Reference: the gates of ISO 3888-1 (reference_path.hpp); the truck's outline must stay inside
// every gated lane. The shipped scenario files are run as they are.

#include <gtest/gtest.h>


#include "cargodyn/scenario/vehicle_tables.hpp"
#include "support/measured.hpp"
#include "cargodyn/vehicle/manoeuvre.hpp"

namespace cargodyn::vehicle {
namespace {

TEST(DoubleLaneChange, RigidCargoAt15MetresPerSecondPassesAllGates) {
    const scenario::VehicleScenario s = scenario::load_vehicle_scenario(
        CARGODYN_SOURCE_DIR "/scenarios/vehicle_lane_change_15_rigid.toml");
    ASSERT_DOUBLE_EQ(s.manoeuvre.entry_speed, 15.0);
    const ManoeuvreResult r = run_manoeuvre(s.truck, s.manoeuvre, s.driver);
    test::record_measuredf("gates %s; peak roll %.2g rad, peak rear LTR %.2g",
                           r.summary.gates_passed ? "passed" : "hit", r.summary.peak_roll_angle,
                           r.summary.peak_load_transfer_ratio[1]);
    EXPECT_TRUE(r.summary.gates_passed);
    EXPECT_TRUE(r.summary.gates_hit.empty()) << "hit: " << (r.summary.gates_hit.empty() ? "" : r.summary.gates_hit[0]);
    // the manoeuvre is a real one: the truck left the entry lane by the lane offset and leaned
    double max_y = 0.0;
    for (const Sample& x : r.samples) max_y = std::max(max_y, x.position.y());
    EXPECT_GT(max_y, 3.0);
    EXPECT_GT(r.summary.peak_roll_angle, 0.02);
    EXPECT_LT(r.summary.peak_load_transfer_ratio[1], 1.0) << "no wheel lift";
}

TEST(DoubleLaneChange, DriverFollowsPathWithinHalfALaneAtEntry) {
    // at the entry gate the truck is still on the straight: the deviation must be tiny
    const scenario::VehicleScenario s = scenario::load_vehicle_scenario(
        CARGODYN_SOURCE_DIR "/scenarios/vehicle_lane_change_15_rigid.toml");
    const ManoeuvreResult r = run_manoeuvre(s.truck, s.manoeuvre, s.driver);
    for (const Sample& x : r.samples)
        if (x.position.x() < 20.0) ASSERT_LT(std::abs(x.path_deviation), 0.05) << "t = " << x.time;
    test::record_measuredf("peak lateral deviation %.2g m",
                           r.summary.peak_lateral_deviation);
    EXPECT_LT(r.summary.peak_lateral_deviation, 1.0);
}

}  // namespace
}  // namespace cargodyn::vehicle
