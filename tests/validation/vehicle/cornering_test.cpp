// Steady-state cornering at low lateral acceleration against the linear single-track model.
// Reference: delta = l/R + (m_f/C_f - m_r/C_r) a_y (Gillespie, Fundamentals of Vehicle Dynamics,
// eq. 6-14), with m_f, m_r the static axle masses and C_f, C_r the axle cornering stiffnesses
// 2 C_Falpha(F_z,static) of the same similarity tyres. Tolerance: 5 % (issue 3). The error
// budget, measured (15 m/s, a_y = 0.39 m/s^2, delta = 0.0105 rad, of which l/R = 0.0084): the
// slip angles match F_y / C_Falpha of each axle within 0.2 %, but the single-track model puts
// the lateral force on the axles in the ratio of their static loads, where the tyres' aligning
// moments (a pneumatic trail of 5 cm, sum M_z = -353 N m) turn the truck out of the bend and
// the front axle must carry 3 % more: +3.5 % on delta. The yaw moment of the rear drive and the
// rolling resistances, unequal left and right with the lateral load transfer, adds 0.8 %; the
// load transfer's change of the degressive C_Falpha cancels between the wheels of an axle to
// < 0.5 %. So the single-track model is 4.5 % low here (measured 1.0447), and with the measured
// aligning moments in its yaw balance (F_yf = (b m a_y - sum M_z) / l) within 1.5 %
// (measured 1.0095), which is the second check.

#include <gtest/gtest.h>

#include <cmath>

#include "cargodyn/scenario/vehicle_tables.hpp"
#include "support/measured.hpp"
#include "cargodyn/vehicle/similarity_tyre.hpp"
#include "cargodyn/vehicle/truck.hpp"

namespace cargodyn::vehicle {
namespace {

TEST(SteadyStateCornering, SteeringAngleMatchesLinearSingleTrackModel) {
    constexpr double tolerance = 0.05;
    constexpr double speed = 15.0;           // [m/s]
    constexpr double steering_command = 0.012;  // [rad] about 0.5 m/s^2 at 15 m/s
    const TruckParameters p =
        scenario::load_truck_parameters(CARGODYN_SOURCE_DIR "/models/truck_18t.toml");
    Truck truck(p);
    truck.set_speed(speed);

    // constant steering, PI speed hold on the rear wheels, 10 s to reach steady state
    TruckControls c;
    c.steering_angle = steering_command;
    double integral = 0.0;
    const double dt = truck.timestep();
    double yaw_rate = 0.0, wheel_angle = 0.0, forward_speed = 0.0, aligning = 0.0;
    int n = 0;
    for (double t = 0.0; t < 10.0; t += dt) {
        const Vec3 v = truck.velocity();
        const double u = std::hypot(v.x(), v.y());
        integral += (speed - u) * dt;
        const double drive = std::max(0.0, 3000.0 * (speed - u) + 2000.0 * integral);
        c.drive_torque = {0.0, 0.0, drive, drive};
        truck.set_controls(c);
        truck.step();
        if (t > 8.0) {
            yaw_rate += truck.cardan_rates().z();
            wheel_angle += truck.steering_angle();
            forward_speed += u;
            for (int w = 0; w < wheel_count; ++w) aligning += truck.wheel(w).aligning_moment;
            ++n;
        }
    }
    yaw_rate /= n;
    wheel_angle /= n;
    forward_speed /= n;
    aligning /= n;

    const double radius = forward_speed / yaw_rate;
    const double lateral_acceleration = forward_speed * yaw_rate;
    const auto loads = static_axle_loads(p);
    const SimilarityTyre front(std::get<SimilarityTyre::Parameters>(p.front_axle.tyre.model)),
        rear(std::get<SimilarityTyre::Parameters>(p.rear_axle.tyre.model));
    const double cf = 2.0 * front.cornering_stiffness(0.5 * loads[0]);
    const double cr = 2.0 * rear.cornering_stiffness(0.5 * loads[1]);
    const double mf = loads[0] / p.gravity, mr = loads[1] / p.gravity;
    const double expected = wheelbase(p) / radius + (mf / cf - mr / cr) * lateral_acceleration;

    ASSERT_GT(lateral_acceleration, 0.3);
    ASSERT_LT(lateral_acceleration, 1.0) << "low lateral acceleration (linear range)";
    test::record_measuredf("wheel angle %.5g rad against %.5g rad (%.4f) at a_y %.2g m/s^2",
                           wheel_angle, expected, wheel_angle / expected, lateral_acceleration);
    EXPECT_NEAR(wheel_angle / expected, 1.0, tolerance)
        << "road-wheel angle " << wheel_angle << " rad, single-track " << expected << " rad (R = "
        << radius << " m, a_y = " << lateral_acceleration << " m/s^2)";

    // the same model with the tyres' aligning moments in its yaw balance
    const double m = mf + mr, l = wheelbase(p), b = l * mf / m;  // b: centre of mass to rear axle
    const double front_force = (b * m * lateral_acceleration - aligning) / l;
    const double rear_force = m * lateral_acceleration - front_force;
    const double with_aligning = l / radius + front_force / cf - rear_force / cr;
    test::record_measuredf("with the aligning moments (%.4g N m) in the yaw balance %.4f", aligning,
                           wheel_angle / with_aligning);
    EXPECT_NEAR(wheel_angle / with_aligning, 1.0, 0.015);
}

}  // namespace
}  // namespace cargodyn::vehicle
