// A quasi-static liquid cargo for the rollover tests: the liquid of a box or horizontal-cylinder
// tank at rest relative to the tank, its free surface normal to gravity, so its weight acts
// through the centroid of the tilted fill of the tank's cross-section (geometry/tilted_fill.hpp,
// exact). No sloshing, no history: the reference a particle liquid must reach when the tank
// tilts slowly (issue 14: the rectangular tank's quasi-static SRT). Only gravity sets the free
// surface, not the tank's acceleration (near zero on a tilt table): a surface that followed the
// acceleration at once, without a liquid's lag, closes a loop through the explicit exchange
// (surface -> torque -> roll acceleration -> surface) that diverged in the box at 30 % fill as the
// truck neared the lift (the added-mass instability of docs/cosim.md).
#pragma once

#include "cargodyn/cargo/cargo_model.hpp"
#include "cargodyn/cargo/rigid_cargo_model.hpp"
#include "cargodyn/geometry/tilted_fill.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace cargodyn::test {

struct QuasiStaticLiquidSpec {
    double mass = 10000.0;       ///< [kg]
    double fill = 0.5;           ///< area fraction of the cross-section [-]
    bool cylinder = false;       ///< false: a box width x height; true: a circle of radius
    double width = 2.1;          ///< box, across (y) [m]
    double height = 1.5;         ///< box, up (z) [m]
    double radius = 0.9;         ///< cylinder [m]
    Vec3 gravity_world = Vec3(0.0, 0.0, -standard_gravity);  ///< [m/s^2]
};

class QuasiStaticLiquidCargo final : public cargo::CargoModel {
  public:
    explicit QuasiStaticLiquidCargo(QuasiStaticLiquidSpec s) : s_(s) {}

    /// The liquid's centroid in the tank frame (origin at the section's centre) with gravity
    /// along `gravity_tank` [m/s^2, tank frame]; the roll plane only (x = 0).
    Vec3 centroid(const Vec3& gravity_tank) const {
        // clamped short of a tank on its side: only a truck already rolling over gets there
        const double limit = 0.5 * std::numbers::pi - 1e-3;
        const double theta = std::clamp(std::atan2(gravity_tank.y(), -gravity_tank.z()), -limit, limit);
        const geometry::LiquidSection section =
            s_.cylinder ? geometry::circle_liquid(s_.radius, s_.fill, theta)
                        : geometry::rectangle_liquid(s_.width, s_.height, s_.fill, theta);
        return Vec3(0.0, section.centroid.y, section.centroid.z);
    }

    cargo::CargoProperties properties() const override {
        cargo::CargoProperties p;
        p.mass = s_.mass;
        p.centre_of_gravity = centroid(s_.gravity_world);
        p.inertia = Mat3::Zero();  // the liquid does not turn with the tank
        p.particles = 0;
        return p;
    }

    double time() const override { return time_; }

    /// The weight and inertial force m (g - a) through the centroid of the fill under gravity,
    /// averaged over the span at its ends and middle (Simpson).
    cargo::CargoWrench advance_to(double t_end, const cargo::MotionFunction& motion) override {
        const double t_mid = 0.5 * (time_ + t_end);
        cargo::CargoWrench mean;
        for (const auto& [t, weight] : {std::pair{time_, 1.0}, {t_mid, 4.0}, {t_end, 1.0}}) {
            const TankMotion m = motion(t);
            const Mat3& r = m.rotation_tank_to_world;
            cargo::CargoProperties at = properties();
            at.centre_of_gravity = centroid(r.transpose() * s_.gravity_world);
            const Wrench world = cargo::rigid_cargo_wrench(at, m, s_.gravity_world);
            mean.world += Wrench{weight / 6.0 * world.force, weight / 6.0 * world.torque};
            const Wrench tank = rotate(r.transpose(), world);
            mean.tank += Wrench{weight / 6.0 * tank.force, weight / 6.0 * tank.torque};
        }
        time_ = t_end;
        return mean;
    }

    std::vector<std::uint8_t> save_state() const override {
        std::vector<std::uint8_t> state(sizeof time_);
        std::memcpy(state.data(), &time_, sizeof time_);
        return state;
    }
    void restore_state(std::span<const std::uint8_t> state) override {
        std::memcpy(&time_, state.data(), sizeof time_);
    }
    std::unique_ptr<cargo::CargoModel> clone() const override {
        return std::make_unique<QuasiStaticLiquidCargo>(*this);
    }
    std::string kind() const override { return "quasi_static_liquid"; }
    std::string label() const override { return "quasi-static liquid"; }

  private:
    QuasiStaticLiquidSpec s_;
    double time_ = 0.0;
};

}  // namespace cargodyn::test
