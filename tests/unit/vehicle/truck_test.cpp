// The MuJoCo truck: topology (17 DOF), static equilibrium against the lever rule, and the
// co-simulation seam (cargo wrench in, tank motion out).

#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "cargodyn/core/error.hpp"
#include "cargodyn/scenario/vehicle_tables.hpp"
#include "cargodyn/vehicle/truck.hpp"
#include "cargodyn/vehicle/truck_mjcf.hpp"

namespace cargodyn::vehicle {
namespace {

TruckParameters default_truck() {
    return scenario::load_truck_parameters(CARGODYN_SOURCE_DIR "/models/truck_18t.toml");
}

/// Run the truck at rest until it has settled.
void settle(Truck& truck, double seconds) {
    const int steps = static_cast<int>(seconds / truck.timestep());
    for (int k = 0; k < steps; ++k) truck.step();
}

TEST(Truck, HasSeventeenDegreesOfFreedom) {
    Truck truck(default_truck());
    EXPECT_EQ(truck.degrees_of_freedom(), 17);
}

TEST(Truck, CommittedMjcfMatchesGenerator) {
    // models/truck_18t.xml is what users open in MuJoCo's viewer; it must be the model we run
    std::ifstream in(CARGODYN_SOURCE_DIR "/models/truck_18t.xml");
    ASSERT_TRUE(in) << "models/truck_18t.xml missing";
    const std::string committed((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(committed, make_truck_mjcf(default_truck()))
        << "regenerate with: cargodyn_vehicle_run --write-mjcf models/truck_18t.toml models/truck_18t.xml";
}

// Reference: lever rule F_f = sum m_i g (x_i - x_r) / l, F_r = m g - F_f, with the masses and
// centres of models/truck_18t.toml summed here independently of the library.
// Tolerance: 0.5 % (issue 3); the truck is dropped from 20 mm and must settle dynamically.
TEST(TruckStaticEquilibrium, AxleLoadsEqualLeverRule) {
    constexpr double tolerance = 0.005;
    const TruckParameters p = default_truck();
    const double g = p.gravity;
    const double xr = p.rear_axle.position_x, l = p.front_axle.position_x - xr;
    const double front_unsprung = p.front_axle.mass + 2 * p.front_axle.tyre.wheel_mass;
    const double rear_unsprung = p.rear_axle.mass + 2 * p.rear_axle.tyre.wheel_mass;
    double moment = front_unsprung * l, mass = front_unsprung + rear_unsprung;
    for (const BodyMass* b : {&p.frame.front, &p.frame.rear, &p.tank.shell, &p.tank.cargo}) {
        moment += b->mass * (b->centre.x() - xr);
        mass += b->mass;
    }
    const double front_reference = moment * g / l;
    const double rear_reference = mass * g - front_reference;

    Truck truck(p);
    mjData* d = truck.data();
    d->qpos[truck.model()->jnt_qposadr[mj_name2id(truck.model(), mjOBJ_JOINT, "chassis_z")]] = 0.02;
    settle(truck, 4.0);

    const double front = truck.wheel(0).normal_force + truck.wheel(1).normal_force;
    const double rear = truck.wheel(2).normal_force + truck.wheel(3).normal_force;
    EXPECT_NEAR(front / front_reference, 1.0, tolerance) << "front " << front << " N";
    EXPECT_NEAR(rear / rear_reference, 1.0, tolerance) << "rear " << rear << " N";
    EXPECT_NEAR(truck.wheel(0).normal_force, truck.wheel(1).normal_force, 1e-6 * front);
}

// The cargo wrench seam: a lateral force F at the tank reference point held on a truck at rest
// must be carried by the tyres (sum of lateral forces = -F) and roll the truck towards F.
// Tolerance: 1 % of F on the mean over 4-10 s (the body roll mode, period about 2 s, is lightly
// damped; its residual swing averages out over two periods).
TEST(TruckCargoWrench, LateralForceIsCarriedByTheTyres) {
    constexpr double force = 5000.0;  // [N]
    constexpr double tolerance = 0.01;
    Truck truck(default_truck());
    Wrench w;
    w.force = Vec3(0.0, force, 0.0);
    truck.set_cargo_wrench(w);
    settle(truck, 4.0);
    double mean = 0.0;
    const int steps = static_cast<int>(6.0 / truck.timestep());
    for (int k = 0; k < steps; ++k) {
        truck.step();
        for (int i = 0; i < wheel_count; ++i) mean += truck.wheel(i).lateral_force / steps;
    }
    EXPECT_NEAR(mean, -force, tolerance * force);
    EXPECT_LT(truck.cardan_angles().x(), 0.0)
        << "a force to the left (+y) above the roll axis leans the body left: negative roll about +x";
}

// Tank motion: at constant speed the tank moves with the truck and has no acceleration.
TEST(TruckTankMotion, FollowsTheTruckAtConstantSpeed) {
    Truck truck(default_truck());
    truck.set_speed(10.0);
    for (int k = 0; k < 200; ++k) truck.step();
    const TankMotion m = truck.tank_motion();
    const TruckParameters p = default_truck();
    EXPECT_NEAR(m.velocity.x(), 10.0, 0.05);
    EXPECT_NEAR(m.position.z(), p.tank.reference_point.z(), 0.01);
    EXPECT_LT(m.acceleration.norm(), 0.5) << "rolling resistance only (~0.06 m/s^2)";
    EXPECT_NEAR(m.rotation_tank_to_world.determinant(), 1.0, 1e-9);
}

// Checkpoints: a truck restored from save_state() into a fresh Truck takes the same steps, bit for
// bit, as the one that went on (braking, so tyre relaxation states and brake forces matter).
void brake_steps(Truck& truck, int steps) {
    TruckControls controls;
    controls.brake_torque = {8000.0, 8000.0, 4000.0, 4000.0};
    controls.steering_angle = 0.01;
    truck.set_controls(controls);
    truck.set_cargo_wrench({Vec3(-2000.0, 100.0, 0.0), Vec3(0.0, 500.0, 0.0)});
    for (int k = 0; k < steps; ++k) truck.step();
}

TEST(TruckState, RestoredTruckContinuesBitForBit) {
    const TruckParameters p = default_truck();
    Truck truck(p);
    truck.set_speed(20.0);
    brake_steps(truck, 400);
    const TruckState saved = truck.save_state();
    brake_steps(truck, 400);

    Truck restarted(p);
    restarted.restore_state(saved);
    brake_steps(restarted, 400);

    const TruckState a = truck.save_state(), b = restarted.save_state();
    EXPECT_EQ(a.time, b.time);
    ASSERT_EQ(a.qpos.size(), b.qpos.size());
    for (std::size_t k = 0; k < a.qpos.size(); ++k) EXPECT_EQ(a.qpos[k], b.qpos[k]) << k;
    for (std::size_t k = 0; k < a.qvel.size(); ++k) EXPECT_EQ(a.qvel[k], b.qvel[k]) << k;
    for (int i = 0; i < wheel_count; ++i) {
        EXPECT_EQ(truck.wheel(i).longitudinal_force, restarted.wheel(i).longitudinal_force) << i;
        EXPECT_EQ(truck.wheel(i).slip_ratio, restarted.wheel(i).slip_ratio) << i;
    }
    const TankMotion ma = truck.tank_motion(), mb = restarted.tank_motion();
    EXPECT_EQ(ma.acceleration, mb.acceleration);
    EXPECT_EQ(ma.angular_velocity, mb.angular_velocity);
    // the truck moved on between the save and the end: not a comparison of equal starts
    EXPECT_LT(a.qvel[0], saved.qvel[0] - 0.5);
}

TEST(TruckState, StateOfAnotherModelIsRefused) {
    const TruckParameters p = default_truck();
    Truck truck(p);
    TruckState state = truck.save_state();
    state.qpos.pop_back();
    EXPECT_THROW(truck.restore_state(state), Error);
}

}  // namespace
}  // namespace cargodyn::vehicle
