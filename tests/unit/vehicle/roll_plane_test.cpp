// Roll-plane model of the tilt table (docs/models/rollover.md): the rigid limit, the symmetric
// truck, and a single-axle case derived here by the energy method, independently of the
// library's assembly of the moment equations (R1)-(R6).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cargodyn/scenario/vehicle_tables.hpp"
#include "cargodyn/vehicle/roll_plane.hpp"

namespace cargodyn::vehicle {
namespace {

TruckParameters default_truck() {
    return scenario::load_truck_parameters(CARGODYN_SOURCE_DIR "/models/truck_18t.toml");
}

/// Every compliance of the roll plane `factor` times stiffer: tyres, springs, anti-roll bars,
/// frame torsion.
TruckParameters stiffened(TruckParameters t, double factor) {
    for (AxleParameters* a : {&t.front_axle, &t.rear_axle}) {
        a->tyre.vertical_stiffness *= factor;
        a->spring_stiffness *= factor;
        a->anti_roll_stiffness *= factor;
    }
    t.frame.torsion_stiffness *= factor;
    return t;
}

/// A truck symmetric about the torsion joint: identical axles 4 m apart, the joint midway, each
/// frame half 6000 kg at 1.5 m height, 1 m from the joint (the rear half's mass split over the
/// rear frame, the shell and the cargo). The roll equations see only each half's m g (z - z_J),
/// its axle's loads and the axle itself, so front and rear are mirror images.
TruckParameters symmetric_truck() {
    TruckParameters t;
    t.front_axle.position_x = 0.0;
    t.rear_axle = t.front_axle;
    t.rear_axle.position_x = -4.0;
    t.frame.torsion_joint = Vec3(-2.0, 0.0, 1.0);
    t.frame.front = {6000.0, Vec3(-1.0, 0.0, 1.5), Vec3(3000.0, 6000.0, 6000.0), Vec3::Zero()};
    t.frame.rear = {1000.0, Vec3(-3.0, 0.0, 1.5), Vec3(500.0, 1000.0, 1000.0), Vec3::Zero()};
    t.tank.shell = {1000.0, Vec3(-3.0, 0.0, 1.5), Vec3(500.0, 1000.0, 1000.0), Vec3::Zero()};
    t.tank.cargo = {4000.0, Vec3(-3.0, 0.0, 1.5), Vec3(2000.0, 4000.0, 4000.0), Vec3::Zero()};
    return t;
}

/// The smallest root of f in (0, pi/2) after a sign change from f(0) > 0, by bisection.
template <class F>
double first_root(F&& f) {
    double lo = 0.0, hi = 1e-3;
    while (f(hi) > 0.0) lo = hi, hi += 1e-3;
    for (int k = 0; k < 200 && hi - lo > 1e-14; ++k) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// Reference: a rigid body tips about its low-side contact line when the resultant of gravity
// passes through it, tan(alpha) = (T/2) / h. Tolerance: 1e-15 (one atan).
TEST(RollPlane, RigidTiltAngleIsAtanOfHalfTrackOverHeight) {
    EXPECT_NEAR(rigid_tilt_angle(1.0, 1.0), 0.25 * std::numbers::pi, 1e-15);
    EXPECT_NEAR(std::tan(rigid_tilt_angle(1.0, 1.5)), 1.0 / 1.5, 1e-15);
    const TruckParameters t = default_truck();
    EXPECT_NEAR(tilt_table_estimate(t).rigid_static_rollover_threshold,
                0.5 * t.track / centre_of_gravity(t).z(), 1e-15);
}

// Reference: the rigid formula above. With every stiffness 1e6 times larger the roll angles at
// lift are ~1e-7 rad, so the roll-plane SRT must equal the rigid one of the same (stiffened)
// truck; tolerance 0.1 % (issue), far above that residual.
TEST(RollPlane, StiffTruckTipsAtTheRigidAngle) {
    const TruckParameters t = stiffened(default_truck(), 1e6);
    const TiltTableEstimate r = tilt_table_estimate(t);
    EXPECT_NEAR(r.static_rollover_threshold / r.rigid_static_rollover_threshold, 1.0, 1e-3);
    EXPECT_LE(r.first_lift_angle, r.last_lift_angle);
    EXPECT_FALSE(r.limited_by_instability);
}

// Reference: a truck with TruckParameters::rigid (make_rigid: no suspension or torsion joints)
// has one roll angle for all four bodies; it must equal the four-angle model with those joints
// 1e6 times stiffer and the same (stiffened) tyres. Tolerance 1e-5 relative on the lift angles
// (the joints' residual roll, P-Delta / K ~ 1e-7 rad, against lift angles of 0.5 rad).
TEST(RollPlane, MadeRigidTruckIsTheStiffJointLimit) {
    const TruckParameters rigid = make_rigid(default_truck());
    TruckParameters stiff_joints = rigid;
    stiff_joints.rigid = false;
    for (AxleParameters* a : {&stiff_joints.front_axle, &stiff_joints.rear_axle}) {
        a->spring_stiffness *= 1e6;
        a->anti_roll_stiffness *= 1e6;
    }
    stiff_joints.frame.torsion_stiffness *= 1e6;
    const TiltTableEstimate r = tilt_table_estimate(rigid);
    const TiltTableEstimate reference = tilt_table_estimate(stiff_joints);
    EXPECT_NEAR(r.first_lift_angle, reference.first_lift_angle, 1e-5 * reference.first_lift_angle);
    EXPECT_NEAR(r.last_lift_angle, reference.last_lift_angle, 1e-5 * reference.last_lift_angle);
    EXPECT_EQ(r.first_lifting_axle, reference.first_lifting_axle);
    EXPECT_LT(r.static_rollover_threshold, r.rigid_static_rollover_threshold);
}

// Reference: compliance lets the masses shift downhill before any wheel lifts, so the compliant
// threshold lies below the rigid one; the first lift comes no later than the last. No tolerance:
// an ordering.
TEST(RollPlane, CompliantTruckTipsBeforeTheRigidOne) {
    const TruckParameters t = default_truck();
    const TiltTableEstimate compliant = tilt_table_estimate(t);
    const TiltTableEstimate rigid = tilt_table_estimate(make_rigid(t));
    EXPECT_LT(compliant.static_rollover_threshold, rigid.static_rollover_threshold);
    EXPECT_LT(compliant.static_rollover_threshold, compliant.rigid_static_rollover_threshold);
    EXPECT_LE(compliant.first_lift_angle, compliant.last_lift_angle);
    EXPECT_GT(compliant.static_rollover_threshold, 0.0);
}

// Reference: a normal force left at the tread patch while the vehicle shifts downhill by
// F_y / k_y shortens the low tyres' lever, so it can only lower the threshold. An ordering.
TEST(RollPlane, NormalForceAtTheTreadPatchLowersTheThreshold) {
    const TruckParameters t = default_truck();
    RollPlaneOptions at_patch;
    at_patch.normal_force_at_tread_patch = true;
    EXPECT_LT(tilt_table_estimate(t, at_patch).static_rollover_threshold,
              tilt_table_estimate(t).static_rollover_threshold);
}

// Reference: mirror symmetry about the torsion joint. Both halves roll alike, the torsion joint
// stays untwisted and both high wheels unload alike, so they lift at the same angle.
// Tolerance: 1e-9 relative on loads and angles (a 4x4 solve), 1e-8 rad on the lift angles
// (bisection to 1e-10 rad).
TEST(RollPlane, SymmetricTruckLiftsFrontAndRearTogether) {
    const TruckParameters t = symmetric_truck();
    for (double alpha : {0.1, 0.3, 0.5}) {
        const RollPlaneState s = tilt_table_state(t, alpha);
        EXPECT_NEAR(s.sprung_roll[0], s.sprung_roll[1], 1e-9 * std::abs(s.sprung_roll[1]));
        EXPECT_NEAR(s.axle_roll[0], s.axle_roll[1], 1e-9 * std::abs(s.axle_roll[1]));
        EXPECT_NEAR(s.high_tyre_load[0], s.high_tyre_load[1], 1e-9 * s.low_tyre_load[1]);
    }
    const TiltTableEstimate r = tilt_table_estimate(t);
    EXPECT_NEAR(r.first_lift_angle, r.last_lift_angle, 1e-8);
}

// Reference, derived here by the energy method. By symmetry the truck above is one axle
// carrying W = W_s + W_u (sprung, unsprung), with tyre roll stiffness K_T = 2 (k_z T^2 / 2) and
// suspension roll stiffness K_S = 2 K_s; tilted by alpha (s = sin, c = cos), the axle rolls by
// phi_a about the ground, the sprung mass by phi_s about the roll centre at z_R. Potential
//   V = W_s (s y_s + c z_s) + W_u (s y_u + c z_u) + K_T phi_a^2 / 2 + K_S (phi_s - phi_a)^2 / 2,
//   y_s = -z_R phi_a - e phi_s,  z_s = z_R cos phi_a + e cos phi_s,  y_u = -z_w phi_a,
//   z_u = z_w cos phi_a,  e = z_G,s - z_R (sprung centre above the roll centre).
// dV/dphi_s = 0:  a (s + c phi_s) = K_S (phi_s - phi_a),                         a = W_s e
// dV/dphi_a = 0:  b (s + c phi_a) = K_T phi_a + K_S (phi_a - phi_s),             b = W_s z_R + W_u z_w
// so phi_s = (a s + K_S phi_a) / (K_S - a c) and, adding the two,
//   g(alpha) = (a + b) s + a c phi_s + (b c - K_T) phi_a = 0
// at the lift, where the high tyre's load (W c / 2 - k_z T phi_a) / 2 per axle vanishes:
// phi_a = W c / (2 k_z T). Heights at alpha: tyres and springs carry c times their level loads,
// so z_R and z_w rise by (1 - c) F_axle / (2 k_z) and the sprung mass by (1 - c) F_spring / (2 k)
// more. With rigid suspension (K_S -> infinity) g = 0 gives tan(alpha) = T / (2 h) - W c /
// (2 k_z T): the rigid value less the axle's roll at lift.
// Tolerance: 1e-9 rad (bisection of both to 1e-10 rad; the same linear model, rounding only).
TEST(RollPlane, SingleAxleLiftAngleMatchesTheEnergyMethod) {
    const TruckParameters t = symmetric_truck();
    const AxleParameters& axle = t.front_axle;
    const double g = t.gravity, kz = axle.tyre.vertical_stiffness, track = t.track;
    const double unsprung_mass = 2.0 * (axle.mass + 2.0 * axle.tyre.wheel_mass);
    const double sprung_mass = 12000.0, zg = 1.5;  // both frame halves of symmetric_truck()
    const double ws = sprung_mass * g, wu = unsprung_mass * g, w = ws + wu;
    const double axle_load = 0.5 * w, spring_load = 0.5 * ws;
    const double zw0 = axle.tyre.unloaded_radius - 0.5 * axle_load / kz;
    const double k_tyres = kz * track * track;
    const double k_suspension =
        2.0 * (0.5 * axle.spring_stiffness * axle.spring_spacing * axle.spring_spacing +
               axle.anti_roll_stiffness);

    const auto g_of = [&](double alpha) {
        const double s = std::sin(alpha), c = std::cos(alpha);
        const double tyre_rise = (1.0 - c) * axle_load / (2.0 * kz);
        const double spring_rise = (1.0 - c) * spring_load / (2.0 * axle.spring_stiffness);
        const double zr = axle.roll_centre_height + tyre_rise, zw = zw0 + tyre_rise;
        const double a = ws * (zg - axle.roll_centre_height + spring_rise);
        const double b = ws * zr + wu * zw;
        const double phi_a = w * c / (2.0 * kz * track);
        const double phi_s = (a * s + k_suspension * phi_a) / (k_suspension - a * c);
        return -((a + b) * s + a * c * phi_s + (b * c - k_tyres) * phi_a);  // > 0 before lift
    };
    const double reference = first_root(g_of);
    const TiltTableEstimate r = tilt_table_estimate(t);
    EXPECT_NEAR(r.first_lift_angle, reference, 1e-9);
    EXPECT_NEAR(r.last_lift_angle, reference, 1e-9);
    EXPECT_LT(reference, rigid_tilt_angle(0.5 * track, centre_of_gravity(t).z()));
}

// Reference: the closed form of the test above with rigid suspension and frame (springs, bars
// and torsion 1e6 times stiffer, tyres as they are): tan(alpha) = T / (2 h(alpha)) - W c /
// (2 k_z T), h(alpha) = h + (1 - c) W / (4 k_z) (the whole truck rises on its tyres).
// Tolerance: 1e-7 rad (the suspension's residual roll, P-Delta / K_S ~ 1e-6 of the tyres').
TEST(RollPlane, RigidSuspensionLiftsWhereTheTyresRollBy) {
    TruckParameters t = symmetric_truck();
    for (AxleParameters* a : {&t.front_axle, &t.rear_axle}) {
        a->spring_stiffness *= 1e6;
        a->anti_roll_stiffness *= 1e6;
    }
    t.frame.torsion_stiffness *= 1e6;
    const double kz = t.front_axle.tyre.vertical_stiffness, track = t.track;
    const double w = total_mass(t) * t.gravity, h = centre_of_gravity(t).z();
    const double reference = first_root([&](double alpha) {
        const double c = std::cos(alpha);
        const double height = h + (1.0 - c) * w / (4.0 * kz);
        return 0.5 * track / height - w * c / (2.0 * kz * track) - std::tan(alpha);
    });
    EXPECT_NEAR(tilt_table_estimate(t).last_lift_angle, reference, 1e-7);
}

// Reference: below the first lift all four wheels carry load and each axle's two loads add up to
// its lever-rule share of W cos(alpha) (the pitch balance does not see the roll). Tolerance
// 1e-9 relative (rounding).
TEST(RollPlane, AxleLoadsFollowTheLeverRuleTimesCosine) {
    const TruckParameters t = default_truck();
    const auto level = static_axle_loads(t);
    const double alpha = 0.5 * tilt_table_estimate(t).first_lift_angle;
    const RollPlaneState s = tilt_table_state(t, alpha);
    for (int i = 0; i < 2; ++i) {
        EXPECT_FALSE(s.lifted[i]);
        EXPECT_GT(s.high_tyre_load[i], 0.0);
        EXPECT_LT(s.high_tyre_load[i], s.low_tyre_load[i]);
        EXPECT_NEAR(s.high_tyre_load[i] + s.low_tyre_load[i], level[i] * std::cos(alpha),
                    1e-9 * level[i]);
        EXPECT_GT(s.sprung_roll[i], s.axle_roll[i]) << "the body leans more than its axle";
    }
}

}  // namespace
}  // namespace cargodyn::vehicle
