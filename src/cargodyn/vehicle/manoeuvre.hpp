// The manoeuvres a vehicle scenario runs (full braking, ISO 3888-1 double lane change, straight
// run, the ISO 16333 tilt table and the ISO 14792 steady-state circle), the time series they
// record and the figures of merit they report.
#pragma once

#include <array>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "cargodyn/vehicle/pid_driver.hpp"
#include "cargodyn/vehicle/reference_path.hpp"
#include "cargodyn/vehicle/truck.hpp"

namespace cargodyn::vehicle {

enum class ManoeuvreKind { braking, double_lane_change, straight, tilt_table, steady_state_circle };

/// Per-wheel brake torques of the paper's load cases 1-3 (Fleissner et al. 2010, Table 4),
/// read as per-wheel torques: {front, rear} [N m].
std::array<double, 2> brake_load_case(int load_case);

struct ManoeuvreConfig {
    ManoeuvreKind kind = ManoeuvreKind::braking;
    double entry_speed = 20.0;               ///< initial forward speed [m/s]
    std::array<double, 2> brake_torque = {10000.0, 5000.0};  ///< per wheel {front, rear} [N m]
    double brake_start_time = 0.5;           ///< [s]
    double time_limit = 15.0;                ///< [s]
    double road_friction = 0.8;              ///< [-]
    double standstill_speed = 0.05;          ///< braking ends below this speed [m/s]
    double run_up = 30.0;                    ///< distance from the start to the first gate [m]
    double lane_offset = 3.5;                ///< ISO 3888-1 offset of the cone lines [m]
    double sample_rate = 500.0;              ///< timeseries rows per second [1/s]
    /// Before t = 0 the truck runs straight at the entry speed, speed held, for this long, and
    /// the manoeuvre starts from the steady state it reached [s] (Manoeuvre::Manoeuvre).
    double settle_time = 2.0;

    // tilt table (ISO 16333; UN R111 annex 4): the truck stands braked on a platform that tilts
    // about the world x axis at ground level, the +y (left) side rising, so the left wheels lift
    double tilt_start_time = 2.0;            ///< level hold after t = 0, cargo and truck together [s]
    double tilt_rate = 0.5 * std::numbers::pi / 180.0;  ///< [rad/s]
    double max_tilt_angle = 45.0 * std::numbers::pi / 180.0;  ///< the run stops here [rad]
    double lift_threshold = 1e-3;            ///< a wheel has lifted once F_z / F_z,static stays
    double lift_time = 0.5;                  ///< below this for this long [-, s]
    /// The platform holds still while a high-side wheel is below the lift threshold, and this
    /// long once it has lifted, so that the angle where the truck can no longer stand does not
    /// depend on the tilt rate [s]
    double lift_hold = 6.0;
    double parking_brake_torque = 20000.0;   ///< on every wheel while the truck stands [N m]
    double srt_threshold = 4.0;              ///< lateral acceleration asked at the threshold [m/s^2]

    // steady-state circle (ISO 14792, slowly increasing speed): a left-hand circle from the
    // start, driven at the entry speed for circle_hold, then faster so that v^2 / R rises at
    // lateral_acceleration_rate, until a wheel lifts or the driver cannot hold the radius
    double circle_radius = 100.0;            ///< [m]
    double circle_hold = 5.0;                ///< on the circle at the entry speed first [s]
    double lateral_acceleration_rate = 0.1;  ///< d(v^2/R)/dt of the target speed [m/s^3]
    double max_path_deviation = 3.0;         ///< the front axle's radius error that ends it [m]
    /// lateral accelerations of the linear range, where the roll and understeer gradients are fitted
    std::array<double, 2> gradient_range = {0.5, 2.5};  ///< [m/s^2]
};


/// One row of the time series.
struct WheelSample {
    double normal_force, longitudinal_force, lateral_force, normalised_normal_force;
    double spin, relative_spin, slip_ratio, slip_angle;
    bool is_locked;
};

struct Sample {
    double time;
    Vec3 position;      ///< centre of gravity [m, world]
    Vec3 velocity;      ///< rear-frame reference point [m/s, world]
    double speed;       ///< horizontal speed [m/s]
    Vec3 cardan;        ///< roll, pitch, yaw [rad]
    Vec3 cardan_rate;   ///< [rad/s]
    std::array<WheelSample, wheel_count> wheels;
    double steering_angle;   ///< road-wheel angle [rad]
    double path_deviation;   ///< y of the front-axle centre minus the path's [m]
    double lateral_acceleration;  ///< speed times yaw rate [m/s^2]
    double road_tilt;             ///< tilt of the road plane about world x [rad]
};

struct ManoeuvreSummary {
    std::string kind;
    double entry_speed = 0.0;
    double duration = 0.0;                       ///< simulated time [s]
    bool stopped = false;                        ///< braking reached standstill
    double stopping_distance = 0.0;              ///< from brake start [m]
    double stopping_time = 0.0;                  ///< from brake start [s]
    double mean_deceleration = 0.0;              ///< speed at brake start / stopping time [m/s^2]
    std::array<std::optional<double>, wheel_count> first_lock_time{};  ///< [s]
    double peak_roll_angle = 0.0;                ///< max |roll| [rad]
    double peak_pitch_angle = 0.0;               ///< max |pitch| [rad]
    std::array<double, 2> peak_load_transfer_ratio{};  ///< max |LTR| front, rear [-]
    double peak_lateral_deviation = 0.0;         ///< max |path deviation| [m]
    double peak_lateral_acceleration = 0.0;      ///< [m/s^2]
    std::vector<std::string> gates_hit;          ///< lanes whose cone lines were crossed
    double worst_gate_excursion = 0.0;           ///< [m]
    bool gates_passed = false;                   ///< lane change complete and no gate hit

    // rollover: the wheels' lift (F_z below the lift threshold for the lift time), at the tilt
    // angle where it began
    std::array<std::optional<double>, wheel_count> lift_angle{};  ///< tilt at lift [rad]
    std::array<std::optional<double>, wheel_count> lift_time{};   ///< time at lift [s]
    std::optional<double> first_lift_angle;      ///< the first high-side wheel's [rad]
    std::optional<double> last_lift_angle;       ///< the last high-side wheel's: the rollover [rad]
    std::string first_lift_wheel;                ///< wheel_names entry, empty if none lifted
    /// static rollover threshold tan(last lift angle) [g]; 0 when no wheel lifted by the limit
    double static_rollover_threshold = 0.0;
    double srt_lateral_acceleration = 0.0;       ///< g tan(last lift angle) [m/s^2]
    double srt_threshold = 0.0;                  ///< asked for [m/s^2]
    bool srt_passed = false;                     ///< srt_lateral_acceleration >= srt_threshold

    // steady-state circle: the lateral acceleration (speed times yaw rate) where the first
    // wheel began to lift, the dynamic rollover threshold; the gradients of the linear range
    std::array<std::optional<double>, wheel_count> lift_lateral_acceleration{};  ///< [m/s^2]
    std::optional<double> first_lift_lateral_acceleration;  ///< [m/s^2]
    double roll_gradient = 0.0;        ///< d(roll)/d(a_y) [rad/(m/s^2)]
    double understeer_gradient = 0.0;  ///< d(delta - l/R)/d(a_y) [rad/(m/s^2)]
    std::string end_reason;            ///< "wheel lift", "radius not held", "time limit"
};

struct ManoeuvreResult {
    std::vector<Sample> samples;
    ManoeuvreSummary summary;
};

/// A manoeuvre as the truck's per-step controller: the driver, the brakes and the speed hold
/// before each step; the monitors (wheel lock, load transfer, roll, gates), the samples and the
/// end conditions after it. Whoever owns time — run_manoeuvre for the truck alone, the
/// co-simulation coupler interval by interval — calls before_step, Truck::step, after_step until
/// finished(). A copy is an independent manoeuvre in the same state (for checkpoints).
class Manoeuvre {
public:
    /// Sets the truck's road friction and entry speed (Truck::set_speed resets its state), then
    /// runs it straight ahead for settle_time, the driver holding the speed (with a feed-forward
    /// of the rolling resistance) and a straight line, until suspension and tyres are at rest
    /// with the load; moves it back to the start and restarts the clock at 0. The normal forces
    /// it then has are the wheels' static ones, F_z / F_z,static = 1 at t = 0. Without this the
    /// truck began in the lever-rule design position and its normal forces swung by 0.4 % over
    /// the first 0.3 s.
    Manoeuvre(Truck& truck, const ManoeuvreConfig& config, const DriverParameters& driver);

    /// The end conditions: standstill after braking, the lane change complete, the time limit.
    bool finished() const;
    /// Driver and controls for the step from the truck's current time.
    void before_step(Truck& truck);
    /// Monitors, samples and end conditions after Truck::step.
    void after_step(Truck& truck);
    /// The time series and the summary; call once, after the last step.
    ManoeuvreResult finish(const Truck& truck);

private:
    /// The steady straight run before t = 0 (see the constructor).
    void run_to_steady_state(Truck& truck);
    /// Each wheel's lift (F_z below the threshold for the lift time), and the tilt table's end.
    void monitor_lift(const Truck& truck);
    /// The steady-state circle's target speed and its end conditions.
    void drive_circle(const Truck& truck);
    /// The circle's roll and understeer gradients, fitted over the linear range.
    void fit_circle_gradients(const Truck& truck);

    ManoeuvreConfig config_;
    DriverParameters driver_parameters_;
    TruckControls controls_;
    std::shared_ptr<const ReferencePath> path_;  ///< shared by copies: the driver points at it
    PidDriver driver_;
    GateMonitor gates_;
    ManoeuvreResult result_;
    double time_limit_;          ///< the loop runs while the time is below this [s]
    long sample_every_;          ///< steps per sample
    long step_ = 0;              ///< steps taken
    double brake_start_speed_ = 0.0, brake_start_x_ = 0.0;
    bool brake_started_ = false, complete_ = false, done_ = false;
    /// each wheel's lift that has begun: {time, tilt, lateral acceleration} at its start
    std::array<std::optional<std::array<double, 3>>, wheel_count> below_since_{};
    double tilt_ = 0.0;          ///< the tilt table's angle after the last step [rad]
    double hold_until_ = -1.0;   ///< the platform holds still until then [s]
    bool lifting_ = false;       ///< a high-side wheel is below the lift threshold, not yet lifted
    double time_ = 0.0;          ///< the truck's time after the last step [s]
};

/// Run one manoeuvre with the truck alone (the cargo wrench stays as it is).
ManoeuvreResult run_manoeuvre(const TruckParameters& truck, const ManoeuvreConfig& manoeuvre,
                              const DriverParameters& driver);

/// Run a manoeuvre on an existing truck (a user MJCF model, or one prepared by a test).
ManoeuvreResult run_manoeuvre(Truck& truck, const ManoeuvreConfig& manoeuvre, const DriverParameters& driver);

const char* manoeuvre_keyword(ManoeuvreKind kind);

}  // namespace cargodyn::vehicle
