// The truck as a MuJoCo multibody model with our tyre, damper, steering-servo, brake and cargo
// forces: one step is mj_step1 -> forces into qfrc_applied -> mj_step2 (architecture.md).
// This class is the co-simulation seam: set_cargo_wrench() in, tank_motion() out.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "cargodyn/core/rigid_motion.hpp"
#include "cargodyn/vehicle/tyre_model.hpp"
#include "cargodyn/vehicle/truck_parameters.hpp"

struct mjModel_;
struct mjData_;

namespace cargodyn::vehicle {

/// What drives the truck during the next steps (held until changed).
struct TruckControls {
    double steering_angle = 0.0;                       ///< actuator road-wheel angle [rad]
    std::array<double, wheel_count> brake_torque{};    ///< available brake torque [N m], >= 0
    std::array<double, wheel_count> drive_torque{};    ///< wheel drive torque, + forward [N m]
    double road_friction = 0.8;                        ///< mu of the road [-]
    /// The road as a tilt table: a plane rotated by this angle about the world x axis through
    /// the origin, the +y side raised [rad]; 0 is the flat road z = 0
    double road_tilt = 0.0;
    double road_tilt_rate = 0.0;                       ///< its angular velocity about x [rad/s]
};

/// One wheel during the last step (forces are those applied over that step).
struct WheelState {
    double normal_force = 0.0;         ///< F_z [N]
    double static_normal_force = 0.0;  ///< F_z of the static design position [N]
    double longitudinal_force = 0.0;   ///< F_x along the wheel heading [N]
    double lateral_force = 0.0;        ///< F_y [N]
    double aligning_moment = 0.0;      ///< M_z [N m]
    double spin = 0.0;                 ///< absolute angular velocity about the axle [rad/s]
    double relative_spin = 1.0;        ///< Omega r_e / V_x: 1 free rolling, 0 locked [-]
    double slip_ratio = 0.0;           ///< relaxed kappa' [-]
    double slip_angle = 0.0;           ///< relaxed alpha' [rad]
    double longitudinal_velocity = 0.0;  ///< V_x of the wheel over the road [m/s]
    double effective_radius = 0.0;     ///< rolling radius r_e, = loaded radius [m]
    double loaded_radius = 0.0;        ///< wheel centre to road [m]
    double brake_torque = 0.0;         ///< brake torque applied (sign: on the spin DOF) [N m]
    bool is_locked = false;            ///< the brake held the wheel at zero relative spin
};

/// Mechanical energy at the start of the last step [J] and the rolling-resistance power then.
struct TruckEnergy {
    double kinetic = 0.0;
    double potential = 0.0;          ///< gravity and MuJoCo joint springs
    double tyre_spring = 0.0;        ///< vertical tyre springs
    double rolling_resistance_power = 0.0;  ///< power taken by rolling resistance, >= 0 [W]
    double total() const { return kinetic + potential + tyre_spring; }
};

/// Everything of a Truck that evolves, for checkpoints of a run (coupled runs included): the
/// MuJoCo integration state, the tyres' transient states, the controls and the cargo wrench held
/// over the next steps, and what the last step left for tank_motion(), the driver and the
/// outputs. Restores into a Truck built from the same parameters and model.
struct TruckState {
    double time = 0.0;                   ///< [s]
    std::vector<double> qpos, qvel, act;  ///< MuJoCo generalised positions, velocities, actuators
    std::vector<double> qacc_warmstart;  ///< MuJoCo solver warm start
    std::array<std::shared_ptr<const TyreModel>, wheel_count> tyres;  ///< copies (clone())
    std::array<WheelState, wheel_count> wheels{};
    TruckControls controls;
    Wrench cargo_wrench;                 ///< [world, about the tank reference point]
    TruckEnergy energy;
    Vec3 tank_velocity_before = Vec3::Zero();          ///< at the start of the last step
    Vec3 tank_angular_velocity_before = Vec3::Zero();  ///< at the start of the last step
    Vec3 front_axle_at_step_start = Vec3::Zero();
};

class Truck {
public:
    /// Build the MJCF text from the parameters (make_truck_mjcf) and load it.
    explicit Truck(const TruckParameters& parameters);
    /// Load a user-edited MJCF text; it must have the bodies and joints of make_truck_mjcf.
    Truck(const TruckParameters& parameters, const std::string& mjcf_text);
    ~Truck();
    Truck(const Truck&) = delete;
    Truck& operator=(const Truck&) = delete;

    /// Put the truck in its design position moving straight ahead at `speed` [m/s], wheels
    /// free rolling, tyre transient states at rest.
    void set_speed(double speed);
    /// Restart the clock at 0 with the truck moved back by `distance` along world x, its state
    /// otherwise kept: the end of the steady run that precedes a manoeuvre.
    void restart_clock(double distance);
    /// Take each wheel's present normal force as its static one (F_z,static of F_z / F_z,static):
    /// the loaded truck's equilibrium, once it has reached it.
    void take_static_normal_forces();
    void set_controls(const TruckControls& controls) { controls_ = controls; }
    const TruckControls& controls() const { return controls_; }

    /// Cargo wrench on the tank: force and torque about the tank reference point, world frame.
    /// Held over the following steps until set again (the co-simulation exchange interval).
    void set_cargo_wrench(const Wrench& wrench) { cargo_wrench_ = wrench; }

    /// Advance one MuJoCo step of timestep() seconds.
    void step();

    /// The state after the last step; restore_state() of it continues bit for bit as this truck
    /// would (given the same controls and cargo wrench from then on).
    TruckState save_state() const;
    /// Throws Error when the state's sizes are not this model's.
    void restore_state(const TruckState& state);

    /// Motion of the tank frame now (pose and velocity at time(); acceleration and angular
    /// acceleration as the mean over the last step).
    TankMotion tank_motion() const;

    double time() const;
    double timestep() const;
    int degrees_of_freedom() const;

    const WheelState& wheel(int i) const { return wheels_[i]; }
    /// Road-wheel steering angle: steering DOF plus steering compliance [rad].
    double steering_angle() const;
    /// Cardan angles roll, pitch, yaw of the rear frame [rad] and their rates [rad/s].
    Vec3 cardan_angles() const;
    Vec3 cardan_rates() const;
    /// Centre of gravity of the whole truck [m, world].
    Vec3 centre_of_gravity() const;
    /// Velocity of the rear-frame reference point (torsion joint) [m/s, world].
    Vec3 velocity() const;
    /// Horizontal position of the front-axle centre [m, world].
    Vec3 front_axle_position() const;
    /// The same at the start of the last step: no kinematics refresh, for per-step controllers.
    const Vec3& front_axle_position_at_step_start() const { return front_axle_at_step_start_; }
    double frame_torsion() const;  ///< front vs rear frame half [rad]
    TruckEnergy energy() const { return energy_; }
    const TruckParameters& parameters() const { return parameters_; }

    /// Generalised position / velocity of a named MuJoCo joint (tests and diagnostics).
    double joint_position(const std::string& joint) const;
    double joint_velocity(const std::string& joint) const;

    mjModel_* model() const { return model_; }
    mjData_* data() const { return data_; }

private:
    struct Dofs;
    void refresh_kinematics() const;
    void compute_wheel_forces();
    void add_damping_and_steering();
    void add_cargo_wrench();
    void add_brake_torques();
    void advance_tyres();
    /// Throw SimulationError when MuJoCo flagged the step at `t` [s] unstable (and reset it).
    void check_stable(double t) const;
    void check_finite() const;

    TruckParameters parameters_;
    mjModel_* model_ = nullptr;
    mjData_* data_ = nullptr;
    std::unique_ptr<Dofs> dofs_;
    std::array<std::unique_ptr<TyreModel>, wheel_count> tyres_;
    std::array<ContactKinematics, wheel_count> contact_{};
    std::array<WheelState, wheel_count> wheels_{};
    TruckControls controls_;
    Wrench cargo_wrench_;
    TruckEnergy energy_;
    Vec3 tank_velocity_before_ = Vec3::Zero();          // at the start of the last step
    Vec3 tank_angular_velocity_before_ = Vec3::Zero();
    Vec3 front_axle_at_step_start_ = Vec3::Zero();
    mutable bool kinematics_stale_ = true;
};

}  // namespace cargodyn::vehicle
