// Tilt table (ISO 16333, UN R111 annex 4) of the 18 t truck with its rigid cargo, the truck alone:
// the static rollover threshold against the rigid-vehicle statics, its independence of the tilt
// rate, and the compliant truck against the rigid one (issue 14).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cargodyn/scenario/vehicle_tables.hpp"
#include "cargodyn/vehicle/manoeuvre.hpp"
#include "cargodyn/vehicle/roll_plane.hpp"
#include "support/measured.hpp"

namespace cargodyn::vehicle {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

TruckParameters default_truck() {
    return scenario::load_truck_parameters(CARGODYN_SOURCE_DIR "/models/truck_18t.toml");
}

ManoeuvreConfig tilt_table(double rate_deg_s) {
    ManoeuvreConfig m;
    m.kind = ManoeuvreKind::tilt_table;
    m.entry_speed = 0.0;
    m.tilt_rate = rate_deg_s * deg;
    m.road_friction = 1.0;
    m.sample_rate = 50.0;
    m.time_limit = m.tilt_start_time + m.max_tilt_angle / m.tilt_rate + 2.0 * m.lift_hold + 2.0;
    return m;
}

ManoeuvreResult run_tilt(const TruckParameters& truck, double rate_deg_s) {
    return run_manoeuvre(truck, tilt_table(rate_deg_s), DriverParameters{});
}

// Reference: a rigid body on a plane tilted by alpha tips when the resultant of gravity passes
// through the line of its low-side contacts: tan(alpha) = (T/2) / h, with h the height of the
// whole vehicle's centre of gravity above the platform and T/2 the half track (the wheels'
// contacts lie below their centres). Tolerance 1 % (issue 14); the rigid truck's tyres are 30x
// stiffer (TruckParameters::rigid): their deflections at the lift move the centre by about 2 mm,
// 0.2 % of T/2. Both high-side wheels must have lifted; a rigid truck on four springs loses the
// stiffer (rear) axle's high wheel first and then stands on three.
TEST(TiltTable, RigidTruckTipsWhereGravityPassesTheLowSideWheels) {
    const TruckParameters truck = make_rigid(default_truck());
    const ManoeuvreResult r = run_tilt(truck, 0.5);
    const ManoeuvreSummary& s = r.summary;
    ASSERT_TRUE(s.last_lift_angle.has_value()) << "no rollover up to the limit angle";
    ASSERT_TRUE(s.lift_angle[0] && s.lift_angle[2]) << "both left wheels must have lifted";
    EXPECT_FALSE(s.lift_angle[1] || s.lift_angle[3]) << "a low-side wheel lifted";
    const double h = r.samples.front().position.z();  // above the level platform, at t = 0
    const double expected = 0.5 * truck.track / h;
    const double ratio = s.static_rollover_threshold / expected;
    test::record_measuredf("tan(alpha) %.4f against (T/2)/h = %.4f (h %.3f m; ratio %.4f); lift at "
                           "%.2f deg (first wheel %s at %.2f deg)",
                           s.static_rollover_threshold, expected, h, ratio,
                           *s.last_lift_angle / deg, s.first_lift_wheel.c_str(),
                           *s.first_lift_angle / deg);
    EXPECT_NEAR(ratio, 1.0, 0.01);
    EXPECT_NEAR(s.srt_lateral_acceleration, truck.gravity * s.static_rollover_threshold, 1e-9);
}

// The tilt is quasi-static: half the default rate must give the same threshold (issue 14: within
// 1 %). The compliant truck: its rear axle lifts first and the platform holds still
// (ManoeuvreConfig::lift_hold). Past the rear lift the roll-plane estimate has no equilibrium
// (the frame's torsion, in series with the front suspension, cannot hold the rear half up), so
// the truck rolls over, slowly since the stiffness falls only a little short: at 0.25 deg/s it
// took more than 3 s, so a 3 s hold let the platform tilt on by 0.26 deg (1.1 %) before the
// front wheel lifted; with the 6 s hold 1, 0.5 and 0.25 deg/s give 0.4925, 0.4924, 0.4923 g.
TEST(TiltTable, ThresholdDoesNotDependOnTheTiltRate) {
    const TruckParameters truck = default_truck();
    const ManoeuvreSummary slow = run_tilt(truck, 0.5).summary;
    const ManoeuvreSummary fast = run_tilt(truck, 0.25).summary;
    ASSERT_TRUE(slow.last_lift_angle && fast.last_lift_angle);
    const double ratio = fast.static_rollover_threshold / slow.static_rollover_threshold;
    test::record_measuredf("SRT %.4f g at 0.5 deg/s, %.4f g at 0.25 deg/s (ratio %.4f); first lift "
                           "%s at %.2f / %.2f deg",
                           slow.static_rollover_threshold, fast.static_rollover_threshold, ratio,
                           slow.first_lift_wheel.c_str(), *slow.first_lift_angle / deg,
                           *fast.first_lift_angle / deg);
    EXPECT_NEAR(ratio, 1.0, 0.01);
    EXPECT_EQ(slow.first_lift_wheel, fast.first_lift_wheel);
}

// The compliant truck rolls on its suspension and tyres towards the low side, which shortens the
// lever of its weight: its threshold lies below the rigid truck's, by as much as the quasi-static
// roll-plane estimate from the suspension, anti-roll bar, frame-torsion and tyre roll
// stiffnesses says (vehicle/roll_plane.hpp, docs/models/rollover.md). Tolerance 10 % of the
// difference (issue 14): the estimate is linear in the roll angles (6-7 deg at the lift).
TEST(TiltTable, CompliantTruckTipsBeforeTheRigidOneByTheRollPlaneEstimate) {
    const TruckParameters compliant_truck = default_truck();
    const TruckParameters rigid_truck = make_rigid(compliant_truck);
    const ManoeuvreSummary compliant = run_tilt(compliant_truck, 0.5).summary;
    const ManoeuvreSummary rigid = run_tilt(rigid_truck, 0.5).summary;
    ASSERT_TRUE(compliant.last_lift_angle && rigid.last_lift_angle);
    const double simulated = rigid.static_rollover_threshold - compliant.static_rollover_threshold;
    const TiltTableEstimate estimate_compliant = tilt_table_estimate(compliant_truck);
    const TiltTableEstimate estimate_rigid = tilt_table_estimate(rigid_truck);
    const double estimated =
        estimate_rigid.static_rollover_threshold - estimate_compliant.static_rollover_threshold;
    test::record_measuredf("SRT compliant %.4f g, rigid %.4f g: %.4f g lower; roll-plane estimate "
                           "%.4f / %.4f g, %.4f g lower (ratio %.3f)",
                           compliant.static_rollover_threshold, rigid.static_rollover_threshold,
                           simulated, estimate_compliant.static_rollover_threshold,
                           estimate_rigid.static_rollover_threshold, estimated, simulated / estimated);
    EXPECT_LT(compliant.static_rollover_threshold, rigid.static_rollover_threshold);
    EXPECT_NEAR(simulated / estimated, 1.0, 0.10);
}

ManoeuvreConfig steady_circle() {
    ManoeuvreConfig m;
    m.kind = ManoeuvreKind::steady_state_circle;
    m.entry_speed = 8.0;
    m.road_friction = 1.0;
    m.sample_rate = 50.0;
    m.time_limit = 80.0;
    return m;
}

DriverParameters circle_driver() {
    DriverParameters d;
    d.integral_gain = 0.05;  // as scenarios/vehicle_steady_circle_rigid.toml
    return d;
}

// ISO 14792's steady-state circle (100 m, the speed raised slowly) against the tilt table
// (issue 14: within 5 %). Both load the truck sideways through its tyres at the ground; they
// differ in that the tilt table's normal component of gravity is g cos(alpha), 0.9 g at the
// lift, so the platform's truck stands on softer-loaded tyres and springs, while on the circle
// the full weight presses down and the lateral forces come from slip, with the aligning moments
// and the steering compliance they bring.
TEST(SteadyStateCircle, FirstWheelLiftsAtTheTiltTableThreshold) {
    const TruckParameters truck = default_truck();
    const ManoeuvreSummary circle = run_manoeuvre(truck, steady_circle(), circle_driver()).summary;
    const ManoeuvreSummary tilt = run_tilt(truck, 0.5).summary;
    ASSERT_EQ(circle.end_reason, "wheel lift");
    ASSERT_TRUE(circle.first_lift_lateral_acceleration && tilt.last_lift_angle);
    const double circle_g = *circle.first_lift_lateral_acceleration / truck.gravity;
    const double ratio = circle_g / tilt.static_rollover_threshold;
    test::record_measuredf("first lift (%s) at %.4f g on the circle, tilt-table SRT %.4f g (ratio %.4f)",
                           circle.first_lift_wheel.c_str(), circle_g, tilt.static_rollover_threshold,
                           ratio);
    EXPECT_EQ(circle.first_lift_wheel, "rear_left");  // the inner wheel of the stiffer axle
    EXPECT_NEAR(ratio, 1.0, 0.05);
}

// The roll gradient on the circle against the roll-plane estimate of the rear frame's roll per
// unit lateral load at a small tilt (both quasi-static, lateral forces at the ground). Tolerance
// 5 %: the circle's gradient is fitted over 0.5-2.5 m/s^2, where the tyres' load-dependent
// stiffness and the steering compliance add their own small roll.
TEST(SteadyStateCircle, RollGradientMatchesTheRollPlaneEstimate) {
    const TruckParameters truck = default_truck();
    const ManoeuvreSummary circle = run_manoeuvre(truck, steady_circle(), circle_driver()).summary;
    const double alpha = 0.1;  // [rad] a small tilt: lateral load g sin(alpha)
    const RollPlaneState state = tilt_table_state(truck, alpha);
    const double estimated = state.sprung_roll[1] / (truck.gravity * std::sin(alpha));
    const double ratio = circle.roll_gradient / estimated;
    test::record_measuredf("roll gradient %.2f deg/g on the circle, roll-plane estimate %.2f deg/g "
                           "(ratio %.4f); understeer gradient %.2f deg/g",
                           circle.roll_gradient / deg * truck.gravity, estimated / deg * truck.gravity,
                           ratio, circle.understeer_gradient / deg * truck.gravity);
    EXPECT_NEAR(ratio, 1.0, 0.05);
}

}  // namespace
}  // namespace cargodyn::vehicle
