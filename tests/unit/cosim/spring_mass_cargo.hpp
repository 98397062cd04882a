// A cargo model for the cosim tests: one point mass on an isotropic spring-damper anchored in the
// tank, integrated in the tank frame with the inertial terms of architecture.md (semi-implicit
// Euler, fixed substeps). It has history (so save/restore matters) and costs nothing.
#pragma once

#include "cargodyn/core/error.hpp"
#include "cargodyn/cargo/cargo_model.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

namespace cargodyn::cosim::testing {

struct SpringMassParameters {
    double mass = 1200.0;                                    ///< [kg]
    Vec3 anchor = Vec3(0.4, -0.1, 1.1);                      ///< spring anchor [m, tank]
    double stiffness = 2.0e5;                                ///< [N/m]
    double damping = 3.0e3;                                  ///< [N s/m]
    double time_step = 1e-4;                                 ///< [s]
    double start_time = 0.0;                                 ///< [s]
    Vec3 gravity_world = Vec3(0.0, 0.0, -standard_gravity);  ///< [m/s^2]
    /// Test hooks: sleep this long in every advance [s]; throw in the advance that starts at or
    /// after this time [s].
    double advance_delay = 0.0;
    double fail_at = INFINITY;
};

class SpringMassCargo final : public cargo::CargoModel {
  public:
    explicit SpringMassCargo(SpringMassParameters p = {}) : p_(p), time_(p.start_time) {}

    cargo::CargoProperties properties() const override {
        cargo::CargoProperties c;
        c.mass = p_.mass;
        c.centre_of_gravity = p_.anchor + u_;
        c.inertia = Mat3::Zero();
        c.particles = 1;
        return c;
    }

    /// Accepts any interval start (the clock jumps to it), for the protocol tests.
    Wrench advance(const cargo::TankMotionInterval& iv) override {
        if (p_.advance_delay > 0.0)
            std::this_thread::sleep_for(std::chrono::duration<double>(p_.advance_delay));
        if (iv.t_begin >= p_.fail_at)
            throw SimulationError("spring-mass cargo: runaway displacement at t = " +
                                  std::to_string(iv.t_begin) + " s (test failure hook)");
        time_ = iv.t_begin;
        return advance_to(iv.t_end, [&](double t) { return cargo::interpolate(iv, t); }).world;
    }

    /// Explicit Euler steps of at most time_step, the motion sampled at each step's middle.
    cargo::CargoWrench advance_to(double t_end, const cargo::MotionFunction& motion) override {
        const double t_begin = time_;
        const double length = t_end - t_begin;
        const int steps = std::max(1, static_cast<int>(std::ceil(length / p_.time_step - 1e-9)));
        const double h = length / steps;
        cargo::CargoWrench sum;
        for (int i = 0; i < steps; ++i) {
            const TankMotion m = motion(t_begin + (i + 0.5) * h);
            const FrameLoads f = make_frame_loads(m, p_.gravity_world);
            const Vec3 r = p_.anchor + u_;
            const Vec3 spring = -p_.stiffness * u_ - p_.damping * w_;  // on the mass [N, tank]
            const Vec3& omega = f.angular_velocity_tank;
            const Vec3 a_rel = spring / p_.mass + f.gravity_tank - f.acceleration_tank -
                               f.angular_acceleration_tank.cross(r) - omega.cross(omega.cross(r)) -
                               2.0 * omega.cross(w_);
            w_ += h * a_rel;
            u_ += h * w_;
            // the tank feels the opposite of the spring force, at the anchor
            const Vec3 force_tank = -spring;
            sum.tank.force += h * force_tank;
            sum.tank.torque += h * p_.anchor.cross(force_tank);
            sum.world.force += h * (m.rotation_tank_to_world * force_tank);
            sum.world.torque += h * (m.rotation_tank_to_world * p_.anchor.cross(force_tank));
        }
        time_ = t_end;
        for (Wrench* w : {&sum.tank, &sum.world}) *w = {w->force / length, w->torque / length};
        return sum;
    }

    std::unique_ptr<cargo::CargoModel> clone() const override { return std::make_unique<SpringMassCargo>(*this); }
    std::string kind() const override { return "spring-mass"; }
    std::string label() const override { return "one spring-mass"; }

    std::vector<std::uint8_t> save_state() const override {
        const double values[7] = {time_, u_.x(), u_.y(), u_.z(), w_.x(), w_.y(), w_.z()};
        std::vector<std::uint8_t> bytes(sizeof values);
        std::memcpy(bytes.data(), values, sizeof values);
        return bytes;
    }

    void restore_state(std::span<const std::uint8_t> state) override {
        double values[7];
        if (state.size() != sizeof values)
            throw IoError("spring-mass cargo: state is " + std::to_string(state.size()) +
                          " bytes, expected 56");
        std::memcpy(values, state.data(), sizeof values);
        time_ = values[0];
        u_ = Vec3(values[1], values[2], values[3]);
        w_ = Vec3(values[4], values[5], values[6]);
    }

    double time() const override { return time_; }

  private:
    SpringMassParameters p_;
    double time_;
    Vec3 u_ = Vec3::Zero();  ///< displacement from the anchor [m, tank]
    Vec3 w_ = Vec3::Zero();  ///< velocity relative to the tank [m/s, tank]
};

/// Tank motion at time t [s] of a braking from 20 m/s (deceleration ramped to 6 m/s^2 in 0.05 s)
/// with a 3 degree, 1.5 Hz roll oscillation; velocity and position integrate the acceleration.
inline TankMotion braking_motion(double t) {
    constexpr double v0 = 20.0, deceleration = 6.0, ramp = 0.05;
    constexpr double roll = 3.0 * 3.14159265358979 / 180.0, omega = 2.0 * 3.14159265358979 * 1.5;
    TankMotion m;
    const double ramp_t = std::min(t, ramp);
    // acceleration ramps linearly to -deceleration over `ramp`, then stays
    const double a = -deceleration * ramp_t / ramp;
    const double v = t < ramp ? v0 - deceleration * t * t / (2 * ramp)
                              : v0 - deceleration * ramp / 2 - deceleration * (t - ramp);
    const double x = t < ramp ? v0 * t - deceleration * t * t * t / (6 * ramp)
                              : v0 * t - deceleration * ramp * ramp / 6 -
                                    deceleration * ramp / 2 * (t - ramp) -
                                    deceleration * (t - ramp) * (t - ramp) / 2;
    m.position = Vec3(x, 0.0, 1.5);
    m.velocity = Vec3(v, 0.0, 0.0);
    m.acceleration = Vec3(a, 0.0, 0.0);
    const double phi = roll * std::sin(omega * t);
    m.rotation_tank_to_world = Eigen::AngleAxisd(phi, Vec3::UnitX()).toRotationMatrix();
    m.angular_velocity = Vec3(roll * omega * std::cos(omega * t), 0.0, 0.0);
    m.angular_acceleration = Vec3(-roll * omega * omega * std::sin(omega * t), 0.0, 0.0);
    return m;
}

/// Interval k of length h [s] of braking_motion.
inline cargo::TankMotionInterval braking_interval(int k, double h) {
    cargo::TankMotionInterval iv;
    iv.t_begin = k * h;
    iv.t_end = (k + 1) * h;
    iv.begin = braking_motion(iv.t_begin);
    iv.end = braking_motion(iv.t_end);
    return iv;
}

}  // namespace cargodyn::cosim::testing
