// A manoeuvre as the truck's per-step controller: the steady run before t = 0, then driver and
// controls (and the tilt table's platform) before each step, monitors (wheel lift among them)
// and samples after it; run_manoeuvre drives it alone.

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
        case ManoeuvreKind::tilt_table: return "tilt_table";
        case ManoeuvreKind::steady_state_circle: return "steady_state_circle";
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
    s.path_deviation = -path.deviation(fa);
    s.lateral_acceleration = s.speed * s.cardan_rate.z();
    s.road_tilt = truck.controls().road_tilt;
    return s;
}

}  // namespace

namespace {

ReferencePath make_path(const Truck& truck, const ManoeuvreConfig& m) {
    const double x0 = truck.front_axle_position().x();
    switch (m.kind) {
        case ManoeuvreKind::double_lane_change:
            return ReferencePath::iso3888_1(truck.parameters().outline.width, x0 + m.run_up, m.lane_offset);
        case ManoeuvreKind::steady_state_circle:
            return ReferencePath::circle(truck.front_axle_position(), m.circle_radius);
        default:
            return ReferencePath::straight(1e9);
    }
}

/// The driver of a manoeuvre: on the circle with the kinematic steering angle fed forward.
DriverParameters driver_for(const ManoeuvreConfig& m, DriverParameters d) {
    if (m.kind == ManoeuvreKind::steady_state_circle) d.curvature_feedforward = true;
    return d;
}

/// Least-squares slope of y over x [-].
double slope_of(const std::vector<std::array<double, 2>>& xy) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [x, y] : xy) sx += x, sy += y, sxx += x * x, sxy += x * y;
    const double n = static_cast<double>(xy.size());
    const double d = n * sxx - sx * sx;
    return xy.size() < 2 || d == 0.0 ? 0.0 : (n * sxy - sx * sy) / d;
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
      driver_(driver_for(m, driver), *path_, m.entry_speed, wheelbase(truck.parameters())),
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
    const bool standing = config_.kind == ManoeuvreKind::tilt_table;  // on its parking brakes
    driver_.preset_drive_torque(standing ? 0.0 : 0.5 * resistance * p.rear_axle.tyre.unloaded_radius);
    const auto steps = std::lround(config_.settle_time / dt);
    for (long k = 0; k < steps; ++k) {
        // the speed held whatever the manoeuvre asks later, so that it starts at its entry speed
        driver_.set_speed_hold(!standing);
        driver_.advance(dt, truck.front_axle_position_at_step_start(), truck.cardan_angles().z(),
                        forward_speed(truck));
        controls_.steering_angle = driver_.steering_angle();
        controls_.drive_torque = {0.0, 0.0, driver_.drive_torque(), driver_.drive_torque()};
        controls_.brake_torque = {};
        if (standing) controls_.brake_torque.fill(config_.parking_brake_torque);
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
    const bool standing = m.kind == ManoeuvreKind::tilt_table;

    // brake onset: remember where and how fast
    if (braking && t >= m.brake_start_time && !brake_started_) {
        brake_started_ = true;
        brake_start_speed_ = speed;
        brake_start_x_ = truck.centre_of_gravity().x();
    }

    // driver and controls
    driver_.set_speed_hold(driver_parameters_.speed_hold && !brake_started_ && !standing);
    driver_.advance(dt, fa, truck.cardan_angles().z(), speed);
    controls_.steering_angle = driver_.steering_angle();
    controls_.drive_torque = {0.0, 0.0, driver_.drive_torque(), driver_.drive_torque()};
    for (int i = 0; i < wheel_count; ++i)
        controls_.brake_torque[i] =
            braking ? ramped_brake_torque(m.brake_torque[i < 2 ? 0 : 1], t, m.brake_start_time,
                                          truck.parameters().brakes.ramp_time)
                    : standing ? m.parking_brake_torque : 0.0;
    // the tilt table's platform over the coming step: tilting after the level hold, up to the
    // limit angle, held still while a high-side wheel is lifting and after it has lifted; its
    // angle at the step's middle
    if (standing) {
        const bool tilting = t + 0.5 * dt > m.tilt_start_time && t >= hold_until_ && !lifting_;
        const double rate = tilting ? m.tilt_rate : 0.0;
        const double end = std::min(tilt_ + rate * dt, m.max_tilt_angle);
        controls_.road_tilt = 0.5 * (tilt_ + end);
        controls_.road_tilt_rate = (end - tilt_) / dt;
        tilt_ = end;
    }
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

    if (m.kind == ManoeuvreKind::tilt_table || m.kind == ManoeuvreKind::steady_state_circle)
        monitor_lift(truck);
    if (m.kind == ManoeuvreKind::steady_state_circle) drive_circle(truck);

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

void Manoeuvre::monitor_lift(const Truck& truck) {
    const ManoeuvreConfig& m = config_;
    ManoeuvreSummary& summary = result_.summary;
    const double t = truck.time();
    const double tilt = truck.controls().road_tilt;
    for (int i = 0; i < wheel_count; ++i) {
        const WheelState& w = truck.wheel(i);
        if (w.normal_force >= m.lift_threshold * w.static_normal_force) {
            below_since_[i].reset();  // down again: a lift must last
            continue;
        }
        if (!below_since_[i]) {
            const Vec3 v = truck.velocity();
            const double lateral = std::hypot(v.x(), v.y()) * truck.cardan_rates().z();
            below_since_[i] = std::array<double, 3>{t, tilt, lateral};
        }
        if (!summary.lift_angle[i] && t - (*below_since_[i])[0] >= m.lift_time - 0.5 * truck.timestep()) {
            summary.lift_time[i] = (*below_since_[i])[0];
            summary.lift_angle[i] = (*below_since_[i])[1];
            summary.lift_lateral_acceleration[i] = (*below_since_[i])[2];
            // a high-side wheel has lifted: hold the platform to see whether the truck still
            // stands on the other wheels at this angle
            if (m.kind == ManoeuvreKind::tilt_table && i % 2 == 0) hold_until_ = t + m.lift_hold;
        }
    }
    // While a high-side wheel is below the threshold but not yet lifted the platform stands
    // still, so the lift is decided at the angle where it began: a wheel that bounces off the
    // platform (a sloshing or noisy cargo excites the wheel hop) stops the tilt for each bounce
    // rather than letting it run on while the truck stands on three wheels.
    lifting_ = false;
    if (m.kind == ManoeuvreKind::tilt_table)
        for (int i = 0; i < wheel_count; i += 2) lifting_ = lifting_ || (below_since_[i] && !summary.lift_angle[i]);
    if (m.kind == ManoeuvreKind::steady_state_circle) {
        // the first wheel that lifts, whichever: the dynamic rollover threshold
        for (int i = 0; i < wheel_count; ++i)
            if (summary.lift_time[i] && !summary.first_lift_lateral_acceleration) {
                summary.first_lift_lateral_acceleration = summary.lift_lateral_acceleration[i];
                summary.first_lift_wheel = wheel_names[i];
                summary.end_reason = "wheel lift";
                done_ = true;
            }
        return;
    }
    // the high (left) side: wheels 0 and 2; the run ends when both have lifted or at the limit
    const auto& front = summary.lift_angle[0];
    const auto& rear = summary.lift_angle[2];
    if ((front || rear) && !summary.first_lift_angle) {
        const bool front_first = front && (!rear || *front <= *rear);
        summary.first_lift_angle = front_first ? *front : *rear;
        summary.first_lift_wheel = wheel_names[front_first ? 0 : 2];
    }
    if (front && rear) {
        summary.last_lift_angle = std::max(*front, *rear);
        done_ = true;
    }
    if (tilt_ >= m.max_tilt_angle && t >= hold_until_ + m.lift_time) done_ = true;
}

void Manoeuvre::drive_circle(const Truck& truck) {
    const ManoeuvreConfig& m = config_;
    const double t = truck.time();
    // speed for the next step: v^2 = v0^2 + R rate (t - hold), once the hold is over
    const double ramp = std::max(0.0, t - m.circle_hold);
    driver_.set_target_speed(
        std::sqrt(m.entry_speed * m.entry_speed + m.circle_radius * m.lateral_acceleration_rate * ramp));
    if (!done_ && t > m.circle_hold &&
        std::abs(path_->deviation(truck.front_axle_position_at_step_start())) > m.max_path_deviation) {
        result_.summary.end_reason = "radius not held";
        done_ = true;
    }
}

void Manoeuvre::fit_circle_gradients(const Truck& truck) {
    const ManoeuvreConfig& m = config_;
    const double l = wheelbase(truck.parameters());
    std::vector<std::array<double, 2>> roll, understeer;
    for (const Sample& s : result_.samples) {
        const double a = s.lateral_acceleration;
        if (s.time < m.circle_hold || a < m.gradient_range[0] || a > m.gradient_range[1]) continue;
        // the radius driven, from speed and yaw rate: the Ackermann part of the wheel angle
        const double radius = s.speed / s.cardan_rate.z();
        roll.push_back({a, s.cardan.x()});
        understeer.push_back({a, s.steering_angle - l / radius});
    }
    result_.summary.roll_gradient = slope_of(roll);
    result_.summary.understeer_gradient = slope_of(understeer);
}

ManoeuvreResult Manoeuvre::finish(const Truck& truck) {
    ManoeuvreSummary& summary = result_.summary;
    if (result_.samples.back().time < truck.time()) result_.samples.push_back(make_sample(truck, *path_));
    summary.duration = truck.time();
    summary.gates_hit = gates_.lanes_hit();
    summary.worst_gate_excursion = gates_.worst_excursion();
    summary.gates_passed = complete_ && summary.gates_hit.empty();
    if (config_.kind == ManoeuvreKind::steady_state_circle) {
        fit_circle_gradients(truck);
        if (summary.end_reason.empty()) summary.end_reason = "time limit";
    }
    if (config_.kind == ManoeuvreKind::tilt_table) {
        summary.srt_threshold = config_.srt_threshold;
        if (summary.last_lift_angle) {
            summary.static_rollover_threshold = std::tan(*summary.last_lift_angle);
            summary.srt_lateral_acceleration =
                truck.parameters().gravity * summary.static_rollover_threshold;
        }
        // nothing lifted up to the limit angle: the threshold is above g tan(limit)
        const double reached = summary.last_lift_angle ? summary.srt_lateral_acceleration
                                                       : truck.parameters().gravity *
                                                             std::tan(config_.max_tilt_angle);
        summary.srt_passed = reached >= config_.srt_threshold;
    }
    return std::move(result_);
}

}  // namespace cargodyn::vehicle
