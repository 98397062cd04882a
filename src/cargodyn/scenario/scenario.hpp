// The scenario as plain structs: what scenario::load_scenario fills from a TOML file, once, for
// every run path. Tables follow shared/design/architecture.md: [run] [tank] [cargo]
// [cargo.granular] [cargo.liquid] [settling] [motion] [output], and for a run with a truck
// [vehicle] [manoeuvre] [driver] [coupling]. All values SI; the TOML layer converts anything
// else.
#pragma once

#include "cargodyn/cargo/reduced_parameters.hpp"
#include "cargodyn/dem/contact_law.hpp"
#include "cargodyn/sph/kernel.hpp"
#include "cargodyn/sph/wall_method.hpp"
#include "cargodyn/scenario/coupling_config.hpp"
#include "cargodyn/scenario/output_config.hpp"
#include "cargodyn/scenario/vehicle_tables.hpp"

#include <cstdint>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cargodyn::scenario {

struct RunConfig {
    std::string name = "run";
    double duration = 1.0;      ///< simulated time of the manoeuvre after settling [s]
    std::uint64_t seed = 1;     ///< seed of the lattice jitter
    int threads = 0;            ///< OpenMP threads; 0 = all cores

    bool operator==(const RunConfig&) const = default;
};

enum class TankShape { box, cylinder, stl };

struct TankConfig {
    TankShape shape = TankShape::box;
    double length = 1.0;            ///< along the tank x axis (driving direction) [m]
    double width = 1.0;             ///< y [m] (box)
    double height = 1.0;            ///< z [m] (box)
    double radius = 0.5;            ///< cylinder radius [m]
    int compartments = 1;           ///< separated by transverse baffles
    double baffle_thickness = 0.02; ///< [m]
    int segments = 48;              ///< facets around a cylinder
    std::filesystem::path mesh;     ///< STL file (shape = stl)
    /// Reference point (centre of gravity of the tank) in mesh coordinates [m]; builders centre
    /// the tank on the origin, STL defaults to the centroid of the enclosed volume.
    std::optional<std::array<double, 3>> reference_point;

    bool operator==(const TankConfig&) const = default;
};

struct GranularConfig {
    double radius = 0.005;            ///< sphere radius [m]
    double density = 2500.0;          ///< solid density [kg/m^3]
    std::string law = dem::HertzMindlin::keyword;  ///< a keyword of dem::contact_law_keywords()
    double restitution = 0.5;         ///< normal coefficient of restitution [-]
    double friction = 0.5;            ///< Coulomb coefficient particle-particle [-]
    double wall_friction = 0.5;       ///< Coulomb coefficient particle-wall [-]
    double rolling_friction = 0.0;    ///< rolling resistance coefficient [-]
    /// The law's own parameters, as its leaf declares them (the other laws' are left unread).
    dem::ContactLaws::ParameterSet law_parameters;
    std::optional<double> time_step;  ///< [s]; derived from stiffness and mass when absent
    double time_step_safety = 0.1;    ///< fraction of the contact duration used as dt [-]
    double skin = 0.0;                ///< Verlet skin [m]; 0 = 0.4 radius

    bool operator==(const GranularConfig&) const = default;
};


/// [cargo.liquid]: weakly compressible SPH (docs/models/sph.md, table 1).
struct LiquidConfig {
    double spacing = 0.01;               ///< initial particle spacing dx [m]
    double density = 1000.0;             ///< reference density rho0 [kg/m^3]
    double speed_of_sound = 20.0;        ///< c0, at least 10x the largest flow speed [m/s]
    double gamma = 7.0;                  ///< Tait exponent [-]
    std::string kernel = "wendland_c2";  ///< a keyword of sph::kernel_keywords()
    double smoothing_ratio = 1.5;        ///< h / dx [-]
    double artificial_viscosity = 0.01;  ///< Monaghan alpha [-]
    double density_diffusion = 0.02;     ///< delta-SPH delta, 0 = off [-]
    double kinematic_viscosity = 0.0;    ///< laminar nu, 0 = off [m^2/s]
    double courant = 0.3;                ///< step-size factor C [-]
    std::string integrator = "verlet";   ///< a keyword of sph::integrator_keywords()
    std::string wall = "boundary_particles";  ///< a keyword of sph::wall_method_keywords()
    /// The wall method's own parameters, as its leaf declares them (the others are left unread).
    sph::WallMethods::ParameterSet wall_parameters;

    bool operator==(const LiquidConfig&) const = default;
};

enum class CargoModelKind { granular, liquid, rigid, reduced };

/// One compartment's liquid modes of a fitted reduced model (an empty direction: theory's).
struct FittedCompartment {
    std::vector<cargo::SloshMode> along;   ///< modes along the tank x axis
    std::vector<cargo::SloshMode> across;  ///< modes along y

    bool operator==(const FittedCompartment&) const = default;
};

/// [cargo.reduced]: the equivalent mechanical model of the settled cargo
/// (docs/models/reduced_cargo.md); a liquid's keys or a granulate's, by what it settles as.
struct ReducedConfig {
    int modes = 2;                  ///< liquid: modes per direction from theory
    double damping_ratio = 0.005;   ///< liquid: the theory's modes' damping ratio [-]
    /// liquid: the liquid's moments of inertia about x, y, z through its centre (roll, pitch,
    /// yaw) over the frozen liquid's: a liquid does not turn with its tank, and what its modes
    /// do not carry is far less [-]
    double roll_inertia_factor = 1.0;
    double pitch_inertia_factor = 1.0;
    double yaw_inertia_factor = 1.0;
    /// A fitted model (cargodyn fit-reduced): a liquid's modes by compartment, or a granulate's
    /// parameters, which replace the table's and the defaults.
    std::optional<std::filesystem::path> parameters;
    std::vector<FittedCompartment> fitted;  ///< the fitted file's liquid modes, by compartment
    /// Granular; friction and restitution default to [cargo.granular]'s wall friction and
    /// restitution, the repose angle to atan of its friction.
    cargo::HeapParameters heap;

    bool operator==(const ReducedConfig&) const = default;
};

struct CargoConfig {
    CargoModelKind model = CargoModelKind::granular;
    std::optional<double> fill_fraction;  ///< of each compartment's height [-]
    std::optional<double> mass;           ///< total cargo mass [kg] (alternative to fill_fraction)
    double jitter = 0.02;                 ///< lattice jitter as a fraction of the radius [-]
    /// Set: the granulate is poured (random spheres deposited with a tuned fill friction) until
    /// the settled bed has this solid fraction in its interior; unset: the lattice fill [-].
    std::optional<double> solid_fraction;
    std::optional<std::filesystem::path> checkpoint;  ///< start from this settled state
    GranularConfig granular;  ///< model granular (or rigid, settled as granular)
    LiquidConfig liquid;      ///< model liquid (or rigid, settled as liquid)
    ReducedConfig reduced;    ///< model reduced
    /// The particle model whose settled state defines the cargo: the model itself, or for a
    /// rigid or reduced cargo the table given ([cargo.granular] or [cargo.liquid]).
    CargoModelKind settles_as = CargoModelKind::granular;

    bool operator==(const CargoConfig&) const = default;
};

struct SettlingConfig {
    double damping_boost = 20.0;       ///< global velocity damping rate while settling [1/s]
    double energy_rate_threshold = 1e-3;  ///< stop when |dE_kin/dt| / (m g L) below this [1/s]
    double max_time = 5.0;             ///< [s]
    double min_time = 0.2;             ///< [s]
    /// a liquid is settled once its centre of gravity has moved less than this times the tank's
    /// height over the last second [1/s]
    double drift_threshold = 1e-4;

    bool operator==(const SettlingConfig&) const = default;
};

/// The settling a cargo gets where [settling] does not say: a granular bed is damped at 20 1/s
/// for 0.2 to 5 s; a liquid at 0.5 1/s for 2 to 20 s, since at 20 1/s it creeps into the gaps
/// the lattice fill leaves along curved walls too slowly to get there in seconds, and falls into
/// them once released (docs/models/sph.md, "Fill and settling").
inline SettlingConfig default_settling(CargoModelKind settles_as) {
    SettlingConfig s;
    if (settles_as == CargoModelKind::liquid) {
        s.damping_boost = 0.5;
        s.min_time = 2.0;
        s.max_time = 20.0;
    }
    return s;
}

enum class MotionKind { rest, constant_acceleration, sine, roll_sine, table };

struct MotionConfig {
    MotionKind kind = MotionKind::rest;
    std::array<double, 3> acceleration{0, 0, 0};  ///< constant_acceleration, world [m/s^2]
    double ramp_time = 0.0;            ///< constant_acceleration reaches its value over this [s]
    std::array<double, 3> initial_velocity{0, 0, 0};  ///< [m/s]
    std::array<double, 3> amplitude{0, 0, 0};  ///< sine: displacement amplitude, world [m]
    double frequency = 1.0;            ///< sine, roll_sine [Hz]
    double roll_amplitude = 0.0;       ///< roll_sine [rad] (TOML: roll_amplitude_deg)
    std::array<double, 3> roll_axis_point{0, 0, 0};  ///< roll axis passes here, tank frame [m]
    std::filesystem::path table;       ///< CSV: t,x,y,z,roll,pitch,yaw

    bool operator==(const MotionConfig&) const = default;
};

struct Scenario {
    std::filesystem::path file;   ///< the scenario file itself
    /// Changed after it was read (Python's Scenario.set): `file` then anchors its relative paths
    /// but is not what runs; scenario.resolved.toml is.
    bool overridden = false;
    RunConfig run;
    TankConfig tank;
    CargoConfig cargo;
    SettlingConfig settling;
    std::optional<MotionConfig> motion;  ///< absent in a coupled run (has_vehicle)
    OutputConfig output;
    /// True when the file has a [vehicle] table: a coupled run, whose vehicle-side tables are
    /// read by the vehicle code, not by load_scenario.
    bool has_vehicle = false;
    /// False only for a vehicle run without [tank] and [cargo], whose load is part of the
    /// vehicle model (rigid cargo); `tank`, `cargo` and `settling` then hold defaults only.
    bool has_cargo = true;
    /// The vehicle-side tables present in the file, in file order ("vehicle", "manoeuvre",
    /// "driver", "coupling").
    std::vector<std::string> vehicle_tables;
    /// A coupled or truck-alone run ([vehicle] + [manoeuvre], and [driver]): the truck, the
    /// manoeuvre and the driver, read from the same file by the vehicle side's reader.
    std::optional<VehicleScenario> vehicle;
    /// [coupling]: with a vehicle always (its defaults when the table is absent), else when the
    /// file has the table (a cargo served over TCP).
    std::optional<CouplingConfig> coupling;
};

}  // namespace cargodyn::scenario
