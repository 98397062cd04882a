// A checkpoint of a coupled run restarts to the same result: braking at load case 3 with a small
// granular cargo and the path-following driver, saved after 0.3 s (truck: Truck::save_state;
// coupler and cargo: Coupler::save_state; driver: PidDriver copied, it is a plain value), run on
// for 0.2 s; then fresh truck, cargo model and coupler are restored from the checkpoint and run
// the same 0.2 s.
// Reference: the uninterrupted run. Tolerance: none, every bit of the exchanged wrenches and of
// the truck's final state must match (the restart takes the steps the run would have taken).

#include "cargodyn/vehicle/brake_lock.hpp"
#include "cargodyn/vehicle/pid_driver.hpp"
#include "cargodyn/vehicle/reference_path.hpp"

#include <gtest/gtest.h>

#include "validation/cosim/cosim_scene.hpp"
#include <bit>
#include <cmath>
#include <cstdint>
#include <omp.h>

namespace cargodyn {
namespace {

bool same_bits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool same_bits(const Vec3& a, const Vec3& b) {
    return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (!same_bits(a[k], b[k])) return false;
    return true;
}

/// The manoeuvre loop of vehicle::run_manoeuvre for straight braking, steps from where the truck
/// is: driver, controls, coupler, truck step.
void run_steps(vehicle::Truck& truck, vehicle::PidDriver& driver, cosim::Coupler& coupler,
               const vehicle::ManoeuvreConfig& m, int steps) {
    const double dt = truck.timestep();
    for (int k = 0; k < steps; ++k) {
        const double t = truck.time();
        const Vec3 angles = truck.cardan_angles();
        const Vec3 v = truck.velocity();
        const double speed = v.x() * std::cos(angles.z()) + v.y() * std::sin(angles.z());
        driver.set_speed_hold(false);
        driver.advance(dt, truck.front_axle_position_at_step_start(), angles.z(), speed);
        vehicle::TruckControls controls;
        controls.road_friction = m.road_friction;
        controls.steering_angle = driver.steering_angle();
        for (int i = 0; i < vehicle::wheel_count; ++i)
            controls.brake_torque[i] =
                vehicle::ramped_brake_torque(m.brake_torque[i < 2 ? 0 : 1], t, m.brake_start_time,
                                             truck.parameters().brakes.ramp_time);
        truck.set_controls(controls);
        coupler.before_vehicle_step(truck);
        truck.step();
    }
}

TEST(CoupledCheckpoint, RestartGivesTheUninterruptedRunBitForBit) {
    omp_set_num_threads(1);
    constexpr int steps_before = 600;  // 0.3 s at 0.5 ms
    constexpr int steps_after = 400;   // 0.2 s
    const cargo::ParticleCargo settled = test::make_granular_cargo({});
    const vehicle::ManoeuvreConfig braking = test::short_braking(1.0, 0.1, 3);
    const vehicle::ReferencePath path = vehicle::ReferencePath::straight(1e9);
    const cosim::CouplerConfig config;

    cargo::GranularCargoModel cargo(std::make_unique<cargo::ParticleCargo>(settled));
    const cargo::CargoProperties properties = cargo.properties();
    const vehicle::TruckParameters parameters = test::coupled_truck(test::truck_18t(), properties);

    // the uninterrupted run, with a checkpoint on the way
    vehicle::Truck truck(parameters);
    truck.set_speed(braking.entry_speed);
    vehicle::PidDriver driver(vehicle::DriverParameters{}, path, braking.entry_speed);
    cosim::Coupler coupler(cargo, config, properties);
    run_steps(truck, driver, coupler, braking, steps_before);
    const vehicle::TruckState truck_saved = truck.save_state();
    const cosim::CouplerState coupler_saved = coupler.save_state();
    const vehicle::PidDriver driver_saved = driver;
    const std::size_t records_saved = coupler.records().size();
    run_steps(truck, driver, coupler, braking, steps_after);
    const vehicle::TruckState truck_end = truck.save_state();

    // the restart: new objects, the cargo model built from the unmoved settled state
    cargo::GranularCargoModel cargo_restarted(std::make_unique<cargo::ParticleCargo>(settled));
    vehicle::Truck truck_restarted(parameters);
    cosim::Coupler coupler_restarted(cargo_restarted, config, properties);
    truck_restarted.restore_state(truck_saved);
    coupler_restarted.restore_state(coupler_saved);
    vehicle::PidDriver driver_restarted = driver_saved;
    run_steps(truck_restarted, driver_restarted, coupler_restarted, braking, steps_after);
    const vehicle::TruckState restarted_end = truck_restarted.save_state();

    const auto& a = coupler.records();
    const auto& b = coupler_restarted.records();
    ASSERT_EQ(b.size(), a.size() - records_saved);
    ASSERT_GT(b.size(), 150u);
    for (std::size_t k = 0; k < b.size(); ++k) {
        const cosim::ExchangeRecord& ra = a[records_saved + k];
        ASSERT_TRUE(same_bits(ra.time, b[k].time)) << "interval " << k;
        ASSERT_TRUE(same_bits(ra.cargo.force, b[k].cargo.force) &&
                    same_bits(ra.cargo.torque, b[k].cargo.torque) &&
                    same_bits(ra.applied.force, b[k].applied.force))
            << "interval " << k << " after the restart, t = " << ra.time << ": "
            << ra.cargo.force.transpose() << " vs " << b[k].cargo.force.transpose();
    }
    EXPECT_TRUE(same_bits(truck_end.time, restarted_end.time));
    EXPECT_TRUE(same_bits(truck_end.qpos, restarted_end.qpos));
    EXPECT_TRUE(same_bits(truck_end.qvel, restarted_end.qvel));
    EXPECT_TRUE(same_bits(cargo.time(), cargo_restarted.time()));
    EXPECT_TRUE(same_bits(driver.steering_angle(), driver_restarted.steering_angle()));
    // the part compared is not at rest: the truck is braking and the cargo surging
    EXPECT_LT(truck_end.qvel[0], truck_saved.qvel[0] - 0.5);
}

}  // namespace
}  // namespace cargodyn
