// The manoeuvres a vehicle scenario runs (full braking, ISO 3888-1 double lane change, straight
// run), the time series they record and the figures of merit they report.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cargodyn/vehicle/pid_driver.hpp"
#include "cargodyn/vehicle/reference_path.hpp"
#include "cargodyn/vehicle/truck.hpp"

namespace cargodyn::vehicle {

enum class ManoeuvreKind { braking, double_lane_change, straight };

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
    double time_ = 0.0;          ///< the truck's time after the last step [s]
};

/// Run one manoeuvre with the truck alone (the cargo wrench stays as it is).
ManoeuvreResult run_manoeuvre(const TruckParameters& truck, const ManoeuvreConfig& manoeuvre,
                              const DriverParameters& driver);

/// Run a manoeuvre on an existing truck (a user MJCF model, or one prepared by a test).
ManoeuvreResult run_manoeuvre(Truck& truck, const ManoeuvreConfig& manoeuvre, const DriverParameters& driver);

const char* manoeuvre_keyword(ManoeuvreKind kind);

}  // namespace cargodyn::vehicle
