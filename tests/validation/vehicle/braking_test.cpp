// Straight full braking of the 18 t truck with rigid cargo: deceleration, load transfer, locking.
// References: shared/reference/validation-data.md sec. 2d (braking physics).

#include <gtest/gtest.h>

#include <cmath>

#include "cargodyn/scenario/vehicle_tables.hpp"
#include "support/measured.hpp"
#include "cargodyn/vehicle/manoeuvre.hpp"
#include "cargodyn/vehicle/similarity_tyre.hpp"

namespace cargodyn::vehicle {
namespace {

TruckParameters default_truck() {
    return scenario::load_truck_parameters(CARGODYN_SOURCE_DIR "/models/truck_18t.toml");
}

ManoeuvreConfig braking(int load_case, double friction) {
    ManoeuvreConfig m;
    m.kind = ManoeuvreKind::braking;
    m.entry_speed = 20.0;
    m.brake_torque = brake_load_case(load_case);
    m.road_friction = friction;
    m.sample_rate = 200.0;
    return m;
}

/// Mean deceleration and mean front-axle load over the constant-torque phase: from 0.5 s after
/// the ramp has ended until the speed falls below 4 m/s (the relaxation tyre's low-speed
/// damping starts below 1 m/s).
struct Plateau {
    double deceleration = 0.0;  // [m/s^2]
    double front_load = 0.0;    // [N]
    double cg_height = 0.0;     // [m]
};

Plateau constant_torque_phase(const ManoeuvreResult& r, const ManoeuvreConfig& m, double ramp) {
    const double start = m.brake_start_time + ramp + 0.5;
    const Sample* first = nullptr;
    const Sample* last = nullptr;
    Plateau p;
    int n = 0;
    for (const Sample& s : r.samples) {
        if (s.time < start || s.speed < 4.0) continue;
        if (!first) first = &s;
        last = &s;
        p.front_load += s.wheels[0].normal_force + s.wheels[1].normal_force;
        p.cg_height += s.position.z();
        ++n;
    }
    EXPECT_GT(n, 20) << "constant-torque phase too short";
    p.deceleration = (first->speed - last->speed) / (last->time - first->time);
    p.front_load /= n;
    p.cg_height /= n;
    return p;
}

// Reference: below locking every wheel transmits F_x = T_b / r, so (m + sum J/r^2) a =
// sum T_b / r + f_r m g, with r the static loaded radius (0.50 m) and the wheels' spin inertia J.
// Tolerance: 3 % (issue 3): r changes by about 1 % with the load transfer, slip is < 2 %.
TEST(StraightBraking, MeanDecelerationEqualsBrakeTorqueOverRadiusAndMass) {
    constexpr double tolerance = 0.03;
    const TruckParameters p = default_truck();
    const ManoeuvreConfig m = braking(1, 0.8);
    const ManoeuvreResult r = run_manoeuvre(p, m, DriverParameters{});
    const Plateau plateau = constant_torque_phase(r, m, p.brakes.ramp_time);

    const double mass = total_mass(p), g = p.gravity;
    const auto loads = static_axle_loads(p);
    const double r_front = static_wheel_centre_height(p.front_axle, loads[0]);
    const double r_rear = static_wheel_centre_height(p.rear_axle, loads[1]);
    const double brake_force = 2.0 * m.brake_torque[0] / r_front + 2.0 * m.brake_torque[1] / r_rear;
    const double rotating = 2.0 * p.front_axle.tyre.spin_inertia / (r_front * r_front) +
                            2.0 * p.rear_axle.tyre.spin_inertia / (r_rear * r_rear);
    const double rolling = rolling_resistance(p.front_axle.tyre.model) * mass * g;
    const double expected = (brake_force + rolling) / (mass + rotating);

    test::record_measuredf("%.4g m/s^2 against %.4g (ratio %.4f)",
                           plateau.deceleration, expected, plateau.deceleration / expected);
    EXPECT_NEAR(plateau.deceleration / expected, 1.0, tolerance)
        << "measured " << plateau.deceleration << " m/s^2, expected " << expected;
    EXPECT_TRUE(r.summary.stopped);
    for (int i = 0; i < wheel_count; ++i)
        EXPECT_FALSE(r.summary.first_lock_time[i]) << wheel_names[i] << " locked below the limit";
}

// Reference: dynamic load transfer dF_zf = m a h / l (validation-data.md sec. 2d), with a the
// measured deceleration and h the measured centre-of-gravity height. Tolerance: 5 % (issue 3):
// the pitch of the sprung mass and the wheels' own inertia shift the load by about 1 %.
TEST(StraightBraking, DynamicLoadTransferEqualsMassTimesDecelerationTimesHeightOverWheelbase) {
    constexpr double tolerance = 0.05;
    const TruckParameters p = default_truck();
    for (int load_case : {1, 3}) {
        const ManoeuvreConfig m = braking(load_case, 0.8);
        const ManoeuvreResult r = run_manoeuvre(p, m, DriverParameters{});
        const Plateau plateau = constant_torque_phase(r, m, p.brakes.ramp_time);
        const double transfer = plateau.front_load - static_axle_loads(p)[0];
        const double expected = total_mass(p) * plateau.deceleration * plateau.cg_height / wheelbase(p);
        test::record_measuredf("LC%d %.5g N against %.5g N (%.4f)",
                               load_case, transfer, expected, transfer / expected);
        EXPECT_NEAR(transfer / expected, 1.0, tolerance)
            << "load case " << load_case << ": " << transfer << " N vs " << expected << " N";
    }
}

// A brake torque beyond the friction limit (load case 3 on a wet road, mu = 0.3: the front
// wheels need 32 kN against mu F_z of about 14 kN) locks the wheels; the summary reports the
// lock times, and a locked wheel stays locked (held by the brake, no chatter) until standstill.
TEST(StraightBraking, TorqueBeyondFrictionLimitLocksWheelsWithoutChatter) {
    const TruckParameters p = default_truck();
    const ManoeuvreConfig m = braking(3, 0.3);
    const ManoeuvreResult r = run_manoeuvre(p, m, DriverParameters{});
    ASSERT_TRUE(r.summary.stopped);
    for (int i = 0; i < wheel_count; ++i) {
        ASSERT_TRUE(r.summary.first_lock_time[i]) << wheel_names[i] << " did not lock";
        const double lock = *r.summary.first_lock_time[i];
        EXPECT_GT(lock, m.brake_start_time);
        EXPECT_LT(lock, m.brake_start_time + 1.5) << "a wheel spins down within about 1 s";
        for (const Sample& s : r.samples) {
            if (s.time <= lock + 0.01 || s.speed < 2.0) continue;
            ASSERT_TRUE(s.wheels[i].is_locked) << wheel_names[i] << " unlocked at " << s.time;
            // the tread stands still on the axle; only the body's pitch rate turns it (< 1 %)
            ASSERT_LT(std::abs(s.wheels[i].relative_spin), 0.01) << wheel_names[i] << " at " << s.time;
        }
    }
    test::record_measuredf("first lock %.3f s front, %.3f s rear; mean deceleration %.3g g",
                           *r.summary.first_lock_time[0], *r.summary.first_lock_time[2],
                           r.summary.mean_deceleration / p.gravity);
    // 2:1 front/rear torque against 42/58 axle loads: the front wheels lock first (sec. 2d)
    EXPECT_LT(*r.summary.first_lock_time[0], *r.summary.first_lock_time[2]);
    // sliding on all wheels: the deceleration is bounded by mu g
    EXPECT_LT(r.summary.mean_deceleration, 0.3 * p.gravity);
    EXPECT_GT(r.summary.mean_deceleration, 0.2 * p.gravity);

    // Reference: with every wheel locked (slip ratio -1) each tyre slides with the similarity
    // tyre's sliding force F_s = F_z s(mu) (the model is linear in F_z at full slip: the
    // similarity scaling divides the load out of the equivalent slip), and the locked wheels add
    // no inertia, so m a = sum_i F_z,i s_i(mu), with the axle loads as they are while sliding.
    // Tolerance: 1 % (measured 0.02 %): room for the tyres' relaxation lag, sigma / V < 0.1 s of a
    // 1.5 s window, but not for a rolling resistance (f_r = 0.006 is 2.5 % of s = 0.238) or a
    // wheel inertia that a locked wheel must not have.
    double last_lock = 0.0;
    for (const auto& t : r.summary.first_lock_time) last_lock = std::max(last_lock, *t);
    const SimilarityTyre front(std::get<SimilarityTyre::Parameters>(p.front_axle.tyre.model)),
        rear(std::get<SimilarityTyre::Parameters>(p.rear_axle.tyre.model));
    const double fz = 1e4;  // any load: the sliding force per unit load does not depend on it
    const double s_front = std::abs(front.steady_forces(-1.0, 0.0, fz, m.road_friction).longitudinal) / fz;
    const double s_rear = std::abs(rear.steady_forces(-1.0, 0.0, fz, m.road_friction).longitudinal) / fz;
    const Sample* first = nullptr;
    const Sample* last = nullptr;
    double predicted = 0.0;
    int n = 0;
    for (const Sample& s : r.samples) {
        if (s.time < last_lock + 0.3 || s.speed < 4.0) continue;
        if (!first) first = &s;
        last = &s;
        predicted += ((s.wheels[0].normal_force + s.wheels[1].normal_force) * s_front +
                      (s.wheels[2].normal_force + s.wheels[3].normal_force) * s_rear) /
                     total_mass(p);
        ++n;
    }
    ASSERT_GT(n, 20) << "sliding phase too short";
    predicted /= n;
    const double sliding = (first->speed - last->speed) / (last->time - first->time);
    test::record_measuredf("sliding %.4f m/s^2 against sum F_z s(mu) / m %.4f (ratio %.4f; "
                           "s = %.4f front, %.4f rear)",
                           sliding, predicted, sliding / predicted, s_front, s_rear);
    EXPECT_NEAR(sliding / predicted, 1.0, 0.01);
}

}  // namespace
}  // namespace cargodyn::vehicle
