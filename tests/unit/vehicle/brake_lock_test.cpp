// The implicit brake-lock solver: stick when the torque suffices, slip at the bound otherwise.

#include <gtest/gtest.h>

#include <cmath>

#include "cargodyn/vehicle/brake_lock.hpp"

namespace cargodyn::vehicle {
namespace {

BrakeLockProblem uncoupled(double free_spin, double torque) {
    BrakeLockProblem p;
    for (int i = 0; i < wheel_count; ++i) {
        p.free_spin[i] = free_spin;
        p.response[i][i] = 1e-4;  // dt / J with dt = 1e-3 s, J = 10 kg m^2
        p.available_torque[i] = torque;
    }
    return p;
}

TEST(BrakeLock, SufficientTorqueStopsTheWheelExactly) {
    const BrakeLockProblem p = uncoupled(0.5, 1e4);  // 5000 N m would stop it
    const BrakeLockSolution s = solve_brake_lock(p);
    for (int i = 0; i < wheel_count; ++i) {
        EXPECT_TRUE(s.locked[i]);
        EXPECT_NEAR(p.free_spin[i] + p.response[i][i] * s.torque[i], 0.0, 1e-12);
    }
}

TEST(BrakeLock, InsufficientTorqueSlipsAtTheBoundAgainstTheSpin) {
    const BrakeLockProblem p = uncoupled(40.0, 1e4);
    const BrakeLockSolution s = solve_brake_lock(p);
    for (int i = 0; i < wheel_count; ++i) {
        EXPECT_FALSE(s.locked[i]);
        EXPECT_DOUBLE_EQ(s.torque[i], -1e4);
    }
}

TEST(BrakeLock, CoupledWheelsStopTogether) {
    // spins coupled through the body (off-diagonal inertia): the torques solve the 4x4 system
    BrakeLockProblem p = uncoupled(0.2, 1e5);
    for (int i = 0; i < wheel_count; ++i)
        for (int j = 0; j < wheel_count; ++j)
            if (i != j) p.response[i][j] = 2e-5;
    p.free_spin = {0.2, -0.1, 0.3, 0.05};
    const BrakeLockSolution s = solve_brake_lock(p);
    for (int i = 0; i < wheel_count; ++i) {
        double spin = p.free_spin[i];
        for (int j = 0; j < wheel_count; ++j) spin += p.response[i][j] * s.torque[j];
        EXPECT_NEAR(spin, 0.0, 1e-9);
        EXPECT_TRUE(s.locked[i]);
    }
}

TEST(BrakeLock, RampReachesFullTorqueAfterRampTime) {
    EXPECT_EQ(ramped_brake_torque(1000.0, 0.4, 0.5, 0.3), 0.0);
    EXPECT_NEAR(ramped_brake_torque(1000.0, 0.65, 0.5, 0.3), 500.0, 1e-9);
    EXPECT_EQ(ramped_brake_torque(1000.0, 2.0, 0.5, 0.3), 1000.0);
}

}  // namespace
}  // namespace cargodyn::vehicle
