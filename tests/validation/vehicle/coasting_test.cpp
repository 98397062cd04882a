// Coasting on a flat road: the only loss is rolling resistance.
// Reference 1 (energy balance): E(t0) - E(t1) = integral of the rolling-resistance power, with E
// the kinetic + gravity + spring (MuJoCo) + tyre-spring energy. Tolerance: 1 % (issue 3); tyre
// slip and damper losses are below 0.1 % once the start transient has died out.
// Reference 2 (analytic cross-check of MuJoCo's dynamics): the speed falls linearly at
// a = f_r m g / (m + sum J / r^2). Tolerance: 2 % (the loaded radius and F_z vary by < 1 %).

#include <gtest/gtest.h>

#include <cmath>

#include "cargodyn/scenario/vehicle_tables.hpp"
#include "support/measured.hpp"
#include "cargodyn/vehicle/truck.hpp"

namespace cargodyn::vehicle {
namespace {

TEST(Coasting, EnergyIsLostOnlyThroughRollingResistance) {
    constexpr double energy_tolerance = 0.01;
    constexpr double deceleration_tolerance = 0.02;
    const TruckParameters p =
        scenario::load_truck_parameters(CARGODYN_SOURCE_DIR "/models/truck_18t.toml");
    Truck truck(p);
    truck.set_speed(20.0);
    const double dt = truck.timestep();
    for (double t = 0.0; t < 1.0; t += dt) truck.step();  // start transient

    truck.step();
    const double e0 = truck.energy().total();
    const double v0 = truck.velocity().x(), t0 = truck.time();
    double rolling_work = 0.0;
    for (int k = 0; k < static_cast<int>(10.0 / dt); ++k) {
        rolling_work += truck.energy().rolling_resistance_power * dt;
        truck.step();
    }
    const double e1 = truck.energy().total();
    const double v1 = truck.velocity().x(), t1 = truck.time();

    const double loss = e0 - e1;
    ASSERT_GT(loss, 0.0);
    test::record_measuredf("energy loss / rolling-resistance work %.5f", loss / rolling_work);
    EXPECT_NEAR(loss / rolling_work, 1.0, energy_tolerance)
        << "energy lost " << loss << " J, rolling-resistance work " << rolling_work << " J";

    const auto loads = static_axle_loads(p);
    const double rf = static_wheel_centre_height(p.front_axle, loads[0]);
    const double rr = static_wheel_centre_height(p.rear_axle, loads[1]);
    const double m = total_mass(p);
    const double rotating = 2.0 * p.front_axle.tyre.spin_inertia / (rf * rf) +
                            2.0 * p.rear_axle.tyre.spin_inertia / (rr * rr);
    const double expected = rolling_resistance(p.front_axle.tyre.model) * m * p.gravity / (m + rotating);
    test::record_measuredf("coast-down deceleration / analytic %.5f",
                           ((v0 - v1) / (t1 - t0)) / expected);
    EXPECT_NEAR(((v0 - v1) / (t1 - t0)) / expected, 1.0, deceleration_tolerance);
}

}  // namespace
}  // namespace cargodyn::vehicle
