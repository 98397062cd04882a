// Every number that defines the two-axle tank truck: bodies, suspension, tyres, brakes, steering.
// Plain data, filled by scenario/vehicle_tables.cpp from a vehicle TOML file (models/truck_18t.toml)
// and turned into an MJCF model by make_truck_mjcf(). Vehicle frame: x forward, y left, z up;
// origin on the ground below the front-axle centre in the static (design) position.
#pragma once

#include <array>
#include <string>

#include "cargodyn/core/types.hpp"
#include "cargodyn/vehicle/tyre_models.hpp"

namespace cargodyn::vehicle {

/// Mass properties of one rigid body; inertia about its centre of gravity, vehicle axes.
struct BodyMass {
    double mass = 0.0;                 ///< [kg]
    Vec3 centre = Vec3::Zero();        ///< centre of gravity [m, vehicle frame, design position]
    Vec3 inertia = Vec3::Zero();       ///< moments Ixx, Iyy, Izz about the centre [kg m^2]
    Vec3 products = Vec3::Zero();      ///< products of inertia Ixy, Ixz, Iyz [kg m^2]
};

/// One wheel position: its radial properties (tyre against a flat road) and its force model.
struct TyreParameters {
    double unloaded_radius = 0.54;       ///< r_0 [m]
    double vertical_stiffness = 8.0e5;   ///< k_z [N/m]
    double vertical_damping = 2.0e3;     ///< c_z [N s/m]
    double spin_inertia = 10.0;          ///< wheel + tyre (+ brake drum) about the axle [kg m^2]
    double wheel_mass = 100.0;           ///< rotating mass at one wheel position [kg]
    /// force characteristic: the model [<axle>.tyre] model names, with its own parameters
    TyreModelParameters model;
};

/// One rigid axle: its own mass, its suspension against the frame, its two wheels.
struct AxleParameters {
    double position_x = 0.0;          ///< axle centre, longitudinal [m, vehicle frame]
    double mass = 700.0;              ///< axle beam without the wheels [kg]
    Vec3 inertia = {300.0, 30.0, 300.0};  ///< axle beam principal moments [kg m^2]
    double spring_stiffness = 3.0e5;  ///< per side [N/m]
    double spring_damping = 1.5e4;    ///< damper per side [N s/m]
    double spring_spacing = 1.0;      ///< lateral distance of the two springs [m]
    double anti_roll_stiffness = 2.0e5;  ///< anti-roll bar, axle roll vs frame [N m/rad]
    double roll_centre_height = 0.6;  ///< height of the axle roll joint above the ground [m]
    TyreParameters tyre;              ///< both wheels of the axle
};

/// The steering system between the driver's actuator and the front wheels.
struct SteeringParameters {
    double inertia = 4.0;             ///< steering box and linkage, at the wheel angle [kg m^2]
    double servo_stiffness = 2.0e5;   ///< actuator servo on the steering DOF [N m/rad]
    double servo_damping = 4.0e3;     ///< [N m s/rad]
    double compliance_inertia = 20.0; ///< steered wheels and knuckles about the kingpin [kg m^2]
    double compliance_stiffness = 2.0e5;  ///< linkage elasticity, wheel vs steering box [N m/rad]
    double compliance_damping = 2.0e3;    ///< [N m s/rad]
    double max_angle = 0.6;           ///< actuator limit of the road-wheel angle [rad]
};

/// The two frame halves and the torsion joint between them.
struct FrameParameters {
    BodyMass front;                    ///< front half: cab, engine, front frame
    BodyMass rear;                     ///< rear half: rear frame, subframe (without the tank shell)
    Vec3 torsion_joint = {-1.5, 0.0, 1.0};  ///< point on the torsion axis (x direction) [m]
    double torsion_stiffness = 3.0e5;  ///< [N m/rad]
    double torsion_damping = 5.0e3;    ///< [N m s/rad]
};

/// The tank body welded to the rear frame and the equivalent rigid cargo welded to the tank.
struct TankParameters {
    Vec3 reference_point = {-3.3, 0.0, 1.9};  ///< tank frame origin [m, vehicle frame]
    BodyMass shell;                    ///< empty tank; centre in the vehicle frame
    BodyMass cargo;                    ///< equivalent rigid cargo; centre in the vehicle frame
};

/// Outline used for the ISO 3888 gates and figures.
struct OutlineParameters {
    double width = 2.5;            ///< overall body width [m]
    double front_overhang = 1.4;   ///< bumper ahead of the front axle [m]
    double rear_overhang = 2.2;    ///< rear end behind the rear axle [m]
};

/// Brake actuation common to all wheels.
struct BrakeParameters {
    double ramp_time = 0.3;  ///< time from zero to full brake torque [s]
};

/// The complete truck.
struct TruckParameters {
    std::string name = "tank_truck_18t";
    FrameParameters frame;
    TankParameters tank;
    AxleParameters front_axle;
    AxleParameters rear_axle;
    double track = 2.0;              ///< lateral distance of the wheel centres [m]
    SteeringParameters steering;
    BrakeParameters brakes;
    OutlineParameters outline;
    double timestep = 5e-4;          ///< MuJoCo step [s]
    double gravity = standard_gravity;  ///< [m/s^2]
    /// A rigid truck (validation): no suspension or frame-torsion joints; make_rigid() has made
    /// its tyres rigid_tyre_factor times stiffer
    bool rigid = false;
};

/// How much stiffer make_rigid() makes the tyres (vertical springs and lateral tread) [-]: the
/// deflections at the tilt table's lift are then about 2 mm (0.2 % of the half track). Not more:
/// the tread deflection is integrated explicitly from the step's starting velocity, which the
/// low-speed damping c keeps stable only while the stiffness stays below c / dt (about 440x),
/// and at 100x the truck's bounce on three wheels grew before the last lift.
constexpr double rigid_tyre_factor = 30.0;

/// The same truck made rigid: `rigid` set (make_truck_mjcf leaves out the axles' bounce and roll
/// joints and the frame torsion), each tyre's vertical and lateral tread stiffness multiplied by
/// rigid_tyre_factor, its vertical damping by ten times the factor (overdamped, so that the
/// slow tilt of a tilt table stays quasi-static). The vehicle-file option `rigid = true`.
TruckParameters make_rigid(TruckParameters truck);

/// Wheel positions, in the order used by every per-wheel array of the vehicle subsystem.
enum class WheelPosition { front_left = 0, front_right = 1, rear_left = 2, rear_right = 3 };
constexpr int wheel_count = 4;
constexpr std::array<const char*, wheel_count> wheel_names = {"front_left", "front_right",
                                                              "rear_left", "rear_right"};

/// Total mass of the truck including cargo [kg].
double total_mass(const TruckParameters& truck);

/// Centre of gravity of the whole truck [m, vehicle frame, design position].
Vec3 centre_of_gravity(const TruckParameters& truck);

/// Static vertical load of each axle (both wheels) by the lever rule [N]: {front, rear}.
std::array<double, 2> static_axle_loads(const TruckParameters& truck);

/// Static loaded height of the wheel centre of an axle: r_0 - F_z,static/k_z [m].
double static_wheel_centre_height(const AxleParameters& axle, double axle_load);

/// Wheelbase: front axle x minus rear axle x [m].
double wheelbase(const TruckParameters& truck);

/// Throw ScenarioError naming the quantity if a combination of parameters is not
/// physical (the TOML layer has already checked each value's range and adds the file name).
void check_truck_parameters(const TruckParameters& truck);

}  // namespace cargodyn::vehicle
