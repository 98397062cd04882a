// Brake torques as dry friction on the wheel spins, solved implicitly so a wheel can lock without
// chatter: a locked wheel stays locked exactly while the available torque exceeds the torque that
// would turn it (a box-constrained linear complementarity problem, projected Gauss-Seidel;
// Moreau-Jean time stepping for Coulomb friction, as MuJoCo's own frictionloss, but exact).
#pragma once

#include <array>

#include "cargodyn/vehicle/truck_parameters.hpp"

namespace cargodyn::vehicle {

/// The four wheel spins over one step, without brake torque.
struct BrakeLockProblem {
    /// Spin velocity of each wheel relative to its axle at the end of the step if no brake
    /// torque acted [rad/s].
    std::array<double, wheel_count> free_spin{};
    /// response[i][j]: change of spin i at the end of the step per unit torque on wheel j,
    /// dt (M^-1)_ij over the spin rows [rad/s per N m]; symmetric positive definite.
    std::array<std::array<double, wheel_count>, wheel_count> response{};
    /// Brake torque each wheel's brake can give now, >= 0 [N m].
    std::array<double, wheel_count> available_torque{};
};

struct BrakeLockSolution {
    std::array<double, wheel_count> torque{};   ///< brake torque on each spin DOF [N m]
    std::array<bool, wheel_count> locked{};     ///< the brake holds the wheel (stick) [-]
};

/// Solve for the brake torques: each |torque_i| <= available_i; where the bound is not reached
/// the wheel ends the step with zero spin (locked), otherwise the torque opposes its spin.
BrakeLockSolution solve_brake_lock(const BrakeLockProblem& problem);

/// Brake torque available at time t for a full torque reached after a linear ramp [N m].
double ramped_brake_torque(double full_torque, double time, double start_time, double ramp_time);

}  // namespace cargodyn::vehicle
