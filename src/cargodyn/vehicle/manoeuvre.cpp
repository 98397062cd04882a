// A manoeuvre as the truck's per-step controller: the steady run before t = 0, then driver and
// controls before each step, monitors and samples after it; run_manoeuvre drives it alone.

#include "cargodyn/vehicle/manoeuvre.hpp"

#include "cargodyn/vehicle/brake_lock.hpp"

#include <algorithm>
#include <cmath>
#include "cargodyn/core/error.hpp"

namespace cargodyn::vehicle {

std::array<double, 2> brake_load_case(int load_case) {
    switch (load_case) {
        case 1: return {10000.0, 5000.0};
        case 2: return {13000.0, 6500.0};
        case 3: return {16000.0, 8000.0};
        default: throw ScenarioError("brake load case must be 1, 2 or 3");
    }
}

const char* manoeuvre_keyword(ManoeuvreKind kind) {
    switch (kind) {
        case ManoeuvreKind::braking: return "braking";
        case ManoeuvreKind::double_lane_change: return "double_lane_change";
        case ManoeuvreKind::straight: return "straight";
    }
    return "unknown";
}

ManoeuvreResult run_manoeuvre(const TruckParameters& parameters, const ManoeuvreConfig& m,
                              const DriverParameters& driver) {
    Truck truck(parameters);
    return run_manoeuvre(truck, m, driver);
}

ManoeuvreResult run_manoeuvre(Truck& truck, const ManoeuvreConfig& m, const DriverParameters& driver) {
    Manoeuvre manoeuvre(truck, m, driver);
    while (!manoeuvre.finished()) {
        manoeuvre.before_step(truck);
        truck.step();
        manoeuvre.after_step(truck);
    }
    return manoeuvre.finish(truck);
}

namespace {

/// Corners of the body outline on the road (world x, y), from the front-axle centre and yaw.
std::array<Vec3, 4> outline_corners(const TruckParameters& p, const Vec3& front_axle, double yaw) {
    const Vec3 ahead(std::cos(yaw), std::sin(yaw), 0.0);
    const Vec3 left(-std::sin(yaw), std::cos(yaw), 0.0);
    const Vec3 front = front_axle + p.outline.front_overhang * ahead;
    const Vec3 rear = front_axle - (wheelbase(p) + p.outline.rear_overhang) * ahead;
    const double half = 0.5 * p.outline.width;
    return {front + half * left, front - half * left, rear + half * left, rear - half * left};
}

Sample make_sample(const Truck& truck, const ReferencePath& path) {
    Sample s;
    s.time = truck.time();
    s.position = truck.centre_of_gravity();
    s.velocity = truck.velocity();
    s.speed = std::hypot(s.velocity.x(), s.velocity.y());
    s.cardan = truck.cardan_angles();
    s.cardan_rate = truck.cardan_rates();
    for (int i = 0; i < wheel_count; ++i) {
        const WheelState& w = truck.wheel(i);
        s.wheels[i] = {w.normal_force,  w.longitudinal_force, w.lateral_force,
                       w.normal_force / w.static_normal_force, w.spin, w.relative_spin,
                       w.slip_ratio,    w.slip_angle,         w.is_locked};
    }
    s.steering_angle = truck.steering_angle();
    const Vec3 fa = truck.front_axle_position();
    s.path_deviation = fa.y() - path.lateral_position(fa.x());
    s.lateral_acceleration = s.speed * s.cardan_rate.z();
    return s;
}

}  // namespace

namespace {

ReferencePath make_path(const Truck& truck, const ManoeuvreConfig& m) {
    const double x0 = truck.front_axle_position().x();
    return m.kind == ManoeuvreKind::double_lane_change
               ? ReferencePath::iso3888_1(truck.parameters().outline.width, x0 + m.run_up, m.lane_offset)
               : ReferencePath::straight(1e9);
}

/// The truck's speed along its heading [m/s].
double forward_speed(const Truck& truck) {
    const Vec3 angles = truck.cardan_angles();
    const Vec3 v = truck.velocity();
    return v.x() * std::cos(angles.z()) + v.y() * std::sin(angles.z());
}

}  // namespace

Manoeuvre::Manoeuvre(Truck& truck, const ManoeuvreConfig& m, const DriverParameters& driver)
    : config_(m),
      driver_parameters_(driver),
      path_([&] {
          controls_.road_friction = m.road_friction;
          truck.set_controls(controls_);
          truck.set_speed(m.entry_speed);
          return std::make_shared<const ReferencePath>(make_path(truck, m));
      }()),
      driver_(driver, *path_, m.entry_speed),
      gates_(*path_),
      time_limit_(m.time_limit - 0.5 * truck.timestep()),
      sample_every_(std::max(1L, std::lround(1.0 / (m.sample_rate * truck.timestep())))),
      time_(truck.time()) {
    run_to_steady_state(truck);
    result_.summary.kind = manoeuvre_keyword(m.kind);
    result_.summary.entry_speed = m.entry_speed;
    result_.samples.push_back(make_sample(truck, *path_));
}

void Manoeuvre::run_to_steady_state(Truck& truck) {
    const double dt = truck.timestep();
    const double start = truck.front_axle_position().x();
    // straight ahead: the run may be longer than a lane change's run-up
    const ReferencePath straight = ReferencePath::straight(1e9);
    driver_.follow(straight);
    // feed-forward of the rolling resistance of all four wheels, driven by the two rear ones, so
    // that the speed hold does not lag behind it (it would take ~10 s to wind up)
    const TruckParameters& p = truck.parameters();
    const double resistance = 0.5 * (rolling_resistance(p.front_axle.tyre.model) +
                                     rolling_resistance(p.rear_axle.tyre.model)) *
                              total_mass(p) * standard_gravity;
    driver_.preset_drive_torque(0.5 * resistance * p.rear_axle.tyre.unloaded_radius);
    const auto steps = std::lround(config_.settle_time / dt);
    for (long k = 0; k < steps; ++k) {
        // the speed held whatever the manoeuvre asks later, so that it starts at its entry speed
        driver_.set_speed_hold(true);
        driver_.advance(dt, truck.front_axle_position_at_step_start(), truck.cardan_angles().z(),
                        forward_speed(truck));
        controls_.steering_angle = driver_.steering_angle();
        controls_.drive_torque = {0.0, 0.0, driver_.drive_torque(), driver_.drive_torque()};
        controls_.brake_torque = {};
        truck.set_controls(controls_);
        truck.step();
    }
    driver_.follow(*path_);
    truck.restart_clock(truck.front_axle_position().x() - start);
    truck.take_static_normal_forces();
    time_ = truck.time();
}

bool Manoeuvre::finished() const { return done_ || time_ >= time_limit_; }

void Manoeuvre::before_step(Truck& truck) {
    const ManoeuvreConfig& m = config_;
    const double t = truck.time();
    const double dt = truck.timestep();
    // driver inputs from the start of the last step (0.5 ms old): no extra kinematics pass
    const Vec3 fa = truck.front_axle_position_at_step_start();
    const double speed = forward_speed(truck);
    const bool braking = m.kind == ManoeuvreKind::braking;

    // brake onset: remember where and how fast
    if (braking && t >= m.brake_start_time && !brake_started_) {
        brake_started_ = true;
        brake_start_speed_ = speed;
        brake_start_x_ = truck.centre_of_gravity().x();
    }

    // driver and controls
    driver_.set_speed_hold(driver_parameters_.speed_hold && !brake_started_);
    driver_.advance(dt, fa, truck.cardan_angles().z(), speed);
    controls_.steering_angle = driver_.steering_angle();
    controls_.drive_torque = {0.0, 0.0, driver_.drive_torque(), driver_.drive_torque()};
    for (int i = 0; i < wheel_count; ++i)
        controls_.brake_torque[i] =
            braking ? ramped_brake_torque(m.brake_torque[i < 2 ? 0 : 1], t, m.brake_start_time,
                                          truck.parameters().brakes.ramp_time)
                    : 0.0;
    truck.set_controls(controls_);
}

void Manoeuvre::after_step(Truck& truck) {
    const ManoeuvreConfig& m = config_;
    ManoeuvreSummary& summary = result_.summary;
    ++step_;
    time_ = truck.time();
    // monitors: every step, so peaks and lock times do not depend on the sample rate
    for (int i = 0; i < wheel_count; ++i) {
        const WheelState& w = truck.wheel(i);
        if (w.is_locked && std::abs(w.longitudinal_velocity) > 0.5 && !summary.first_lock_time[i])
            summary.first_lock_time[i] = truck.time();
    }
    for (int axle = 0; axle < 2; ++axle) {
        const double left = truck.wheel(2 * axle).normal_force;
        const double right = truck.wheel(2 * axle + 1).normal_force;
        if (left + right > 0.0)
            summary.peak_load_transfer_ratio[axle] =
                std::max(summary.peak_load_transfer_ratio[axle], std::abs(right - left) / (left + right));
    }
    const Vec3 now = truck.cardan_angles();
    summary.peak_roll_angle = std::max(summary.peak_roll_angle, std::abs(now.x()));
    summary.peak_pitch_angle = std::max(summary.peak_pitch_angle, std::abs(now.y()));
    const Vec3 fa_now = truck.front_axle_position_at_step_start();
    const TruckParameters& p = truck.parameters();
    gates_.check(outline_corners(p, fa_now, now.z()), truck.time());

    if (step_ % sample_every_ == 0) {
        result_.samples.push_back(make_sample(truck, *path_));
        const Sample& s = result_.samples.back();
        summary.peak_lateral_deviation = std::max(summary.peak_lateral_deviation, std::abs(s.path_deviation));
        summary.peak_lateral_acceleration =
            std::max(summary.peak_lateral_acceleration, std::abs(s.lateral_acceleration));
    }

    // end conditions
    const Vec3 v_now = truck.velocity();
    const double speed_now = std::hypot(v_now.x(), v_now.y());
    if (brake_started_ && speed_now < m.standstill_speed) {
        summary.stopped = true;
        summary.stopping_time = truck.time() - m.brake_start_time;
        summary.stopping_distance = truck.centre_of_gravity().x() - brake_start_x_;
        summary.mean_deceleration = brake_start_speed_ / summary.stopping_time;
        done_ = true;
    } else if (m.kind == ManoeuvreKind::double_lane_change &&
               outline_corners(p, fa_now, now.z())[2].x() > path_->end()) {
        complete_ = true;
        done_ = true;
    }
}

ManoeuvreResult Manoeuvre::finish(const Truck& truck) {
    ManoeuvreSummary& summary = result_.summary;
    if (result_.samples.back().time < truck.time()) result_.samples.push_back(make_sample(truck, *path_));
    summary.duration = truck.time();
    summary.gates_hit = gates_.lanes_hit();
    summary.worst_gate_excursion = gates_.worst_excursion();
    summary.gates_passed = complete_ && summary.gates_hit.empty();
    return std::move(result_);
}

}  // namespace cargodyn::vehicle
