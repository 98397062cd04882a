// Projected Gauss-Seidel on the four brake torques (see brake_lock.hpp).

#include "cargodyn/vehicle/brake_lock.hpp"

#include <algorithm>
#include <cmath>

namespace cargodyn::vehicle {

BrakeLockSolution solve_brake_lock(const BrakeLockProblem& p) {
    BrakeLockSolution s;
    constexpr int max_sweeps = 50;
    double scale = 1e-300;
    for (double t : p.available_torque) scale = std::max(scale, t);

    for (int sweep = 0; sweep < max_sweeps; ++sweep) {
        double change = 0.0;
        for (int i = 0; i < wheel_count; ++i) {
            if (!(p.available_torque[i] > 0.0)) {
                s.torque[i] = 0.0;
                continue;
            }
            // the torque that stops wheel i given the others, projected onto the friction box
            double spin = p.free_spin[i];
            for (int j = 0; j < wheel_count; ++j)
                if (j != i) spin += p.response[i][j] * s.torque[j];
            const double stop = -spin / p.response[i][i];
            const double t = std::clamp(stop, -p.available_torque[i], p.available_torque[i]);
            change = std::max(change, std::abs(t - s.torque[i]));
            s.torque[i] = t;
        }
        if (change <= 1e-12 * scale) break;
    }
    for (int i = 0; i < wheel_count; ++i)
        s.locked[i] = p.available_torque[i] > 0.0 &&
                      std::abs(s.torque[i]) < p.available_torque[i] * (1.0 - 1e-9);
    return s;
}

double ramped_brake_torque(double full_torque, double time, double start_time, double ramp_time) {
    if (time < start_time) return 0.0;
    if (ramp_time <= 0.0) return full_torque;
    return full_torque * std::min(1.0, (time - start_time) / ramp_time);
}

}  // namespace cargodyn::vehicle
