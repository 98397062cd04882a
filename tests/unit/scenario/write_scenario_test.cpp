// write_scenario against load_scenario: the resolved text loads back to the same structs (every
// value bit for bit), and resolving a resolved file gives the same text. Fixtures set every key
// the loader reads, each off its default, so a key the writer leaves out, or writes under another
// name, makes a test fail (the loader rejects unknown keys; a missing one reads as its default).

#include "cargodyn/scenario/write_scenario.hpp"

#include "cargodyn/scenario/load_scenario.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <unistd.h>

namespace cargodyn::scenario {
namespace {

namespace fs = std::filesystem;
const fs::path source_dir(CARGODYN_SOURCE_DIR);

/// The vehicle side, field by field (the vehicle structs have no operator==); the truck itself
/// comes from the vehicle file, which the resolved file names, so only what the scenario sets.
void expect_same_vehicle(const VehicleScenario& a, const VehicleScenario& b) {
    EXPECT_EQ(a.vehicle_file, b.vehicle_file);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.mjcf, b.mjcf);
    EXPECT_EQ(a.figures, b.figures);
    EXPECT_EQ(a.csv_precision, b.csv_precision);
    EXPECT_EQ(a.truck.timestep, b.truck.timestep);
    const auto& ca = a.truck.tank.cargo;
    const auto& cb = b.truck.tank.cargo;
    EXPECT_EQ(ca.mass, cb.mass);
    EXPECT_EQ(ca.centre, cb.centre);
    EXPECT_EQ(ca.inertia, cb.inertia);
    EXPECT_EQ(ca.products, cb.products);
    const auto& ma = a.manoeuvre;
    const auto& mb = b.manoeuvre;
    EXPECT_EQ(ma.kind, mb.kind);
    EXPECT_EQ(ma.entry_speed, mb.entry_speed);
    EXPECT_EQ(ma.brake_torque, mb.brake_torque);
    EXPECT_EQ(ma.brake_start_time, mb.brake_start_time);
    EXPECT_EQ(ma.time_limit, mb.time_limit);
    EXPECT_EQ(ma.road_friction, mb.road_friction);
    EXPECT_EQ(ma.standstill_speed, mb.standstill_speed);
    EXPECT_EQ(ma.run_up, mb.run_up);
    EXPECT_EQ(ma.lane_offset, mb.lane_offset);
    EXPECT_EQ(ma.sample_rate, mb.sample_rate);
    EXPECT_EQ(ma.settle_time, mb.settle_time);
    const auto& da = a.driver;
    const auto& db = b.driver;
    EXPECT_EQ(da.preview_distance, db.preview_distance);
    EXPECT_EQ(da.proportional_gain, db.proportional_gain);
    EXPECT_EQ(da.integral_gain, db.integral_gain);
    EXPECT_EQ(da.derivative_gain, db.derivative_gain);
    EXPECT_EQ(da.actuator_time_constant, db.actuator_time_constant);
    EXPECT_EQ(da.speed_hold, db.speed_hold);
    EXPECT_EQ(da.speed_gain, db.speed_gain);
    EXPECT_EQ(da.speed_integral_gain, db.speed_integral_gain);
    EXPECT_EQ(da.max_drive_torque, db.max_drive_torque);
}

/// `b` (loaded from the resolved file of `a`) is the scenario `a`, but for the file it came from
/// and the table order; [output] samples_per_second is filled in with the run's default.
void expect_same(const Scenario& a, const Scenario& b) {
    EXPECT_EQ(a.run, b.run);
    EXPECT_EQ(a.has_cargo, b.has_cargo);
    EXPECT_EQ(a.has_vehicle, b.has_vehicle);
    EXPECT_EQ(a.tank, b.tank);
    EXPECT_EQ(a.cargo, b.cargo);
    EXPECT_EQ(a.settling, b.settling);
    EXPECT_EQ(a.motion, b.motion);
    EXPECT_EQ(samples_per_second(a.output, a.has_vehicle), samples_per_second(b.output, b.has_vehicle));
    OutputConfig ao = a.output, bo = b.output;
    ao.samples_per_second = bo.samples_per_second;
    EXPECT_EQ(ao, bo);
    EXPECT_EQ(a.coupling.has_value(), b.coupling.has_value());
    if (a.coupling && b.coupling) {
        CouplingConfig ac = *a.coupling;
        ac.token = b.coupling->token;  // left out of the resolved file (a secret)
        EXPECT_EQ(ac, *b.coupling);
    }
    ASSERT_EQ(a.vehicle.has_value(), b.vehicle.has_value());
    if (a.vehicle) expect_same_vehicle(*a.vehicle, *b.vehicle);
}

class WriteScenario : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("cargodyn_write_scenario_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path write(const std::string& name, const std::string& text) const {
        std::ofstream(dir_ / name) << text;
        return dir_ / name;
    }

    /// Load `file`, write it, load that and write again: the structs and the texts must agree.
    /// Returns the resolved text.
    std::string round_trip(const fs::path& file) const {
        const Scenario original = load_scenario(file);
        const std::string text = write_scenario(original);
        const fs::path resolved = write(file.stem().string() + ".resolved.toml", text);
        Scenario again;
        try {
            again = load_scenario(resolved);
        } catch (const std::exception& e) {
            ADD_FAILURE() << file << ": its resolved file does not load: " << e.what() << "\n" << text;
            return text;
        }
        expect_same(original, again);
        EXPECT_EQ(write_scenario(again), text) << file;
        return text;
    }

    fs::path dir_;
};

TEST_F(WriteScenario, EveryShippedScenarioResolvesToItself) {
    int count = 0;
    for (const auto& e : fs::recursive_directory_iterator(source_dir / "scenarios")) {  // rollover/ too
        if (e.path().extension() != ".toml") continue;
        SCOPED_TRACE(e.path().string());
        round_trip(e.path());
        ++count;
    }
    EXPECT_GT(count, 20);
}

// a box tank, granular spheres with the linear law, a rolling motion, a served cargo's [coupling]
TEST_F(WriteScenario, EveryKeyOfAGranularCargoOffItsDefault) {
    const std::string text = round_trip(write("granular.toml", R"([run]
name = "every_key"
duration = 0.123456789012345
seed = 9007199254740991
threads = 3
[tank]
shape = "box"
length = 1.1
width = 0.7
height = 0.3
compartments = 2
baffle_thickness = 0.03
reference_point = [0.1, -0.2, 0.3]
[cargo]
model = "granular"
fill_fraction = 0.3333333333333333
jitter = 0.07
solid_fraction = 0.61
checkpoint = "no/such.ckpt"
[cargo.granular]
radius = 0.0123
density = 2600.5
law = "linear_spring_dashpot"
restitution = 0.31
friction = 0.41
wall_friction = 0.27
rolling_friction = 0.013
normal_stiffness = 12345.678
tangential_stiffness_ratio = 0.3
time_step = 1.25e-5
time_step_safety = 0.07
skin = 0.002
[settling]
damping_boost = 11.5
energy_rate_threshold = 2e-4
max_time = 1.7
min_time = 0.35
[motion]
kind = "roll_sine"
roll_amplitude_deg = 7.3
frequency = 0.83
roll_axis_point = [0.0, 0.0, -0.5]
[output]
frames_per_second = 12.5
samples_per_second = 250.0
figures = false
csv_precision = 17
[coupling]
exchange_interval = 0.002
transport = "tcp"
host = "10.0.0.2"
port = 4711
token = "s3cr3t-token"
timeout = 12.5
rigid_split = false
)"));
    EXPECT_EQ(text.find("s3cr3t-token"), std::string::npos) << "the token is written:\n" << text;
    EXPECT_NE(text.find("checkpoint = \"" + (dir_ / "no/such.ckpt").string() + "\""), std::string::npos)
        << "paths are absolute:\n" << text;
}

// a cylinder of liquid with penalty walls, a constant acceleration
TEST_F(WriteScenario, EveryKeyOfALiquidCargoOffItsDefault) {
    round_trip(write("liquid.toml", R"([run]
duration = 2.0
[tank]
shape = "cylinder"
radius = 0.45
length = 2.0
segments = 40
compartments = 3
baffle_thickness = 0.01
[cargo]
model = "liquid"
mass = 123.456
[cargo.liquid]
spacing = 0.02
density = 998.2
speed_of_sound = 18.0
gamma = 7.5
kernel = "cubic_spline"
smoothing_ratio = 1.3
artificial_viscosity = 0.05
density_diffusion = 0.15
kinematic_viscosity = 1e-6
courant = 0.25
wall = "penalty"
wall_stiffness_factor = 2.5
wall_damping_ratio = 0.7
[motion]
kind = "constant_acceleration"
acceleration = [-3.1, 0.2, 0.0]
ramp_time = 0.15
initial_velocity = [10.0, 0.0, 0.0]
)"));
}

// a rigid cargo settled as liquid; a sine motion
TEST_F(WriteScenario, ARigidCargoSettledAsLiquid) {
    round_trip(write("rigid.toml", R"([run]
duration = 2.0
[tank]
shape = "box"
length = 1.0
width = 0.5
height = 0.5
[cargo]
model = "rigid"
fill_fraction = 0.5
[cargo.liquid]
spacing = 0.05
speed_of_sound = 20.0
[motion]
kind = "sine"
amplitude = [0.01, 0.02, 0.0]
frequency = 1.5
)"));
}

// an STL tank (its centroid as reference point) and a motion table
TEST_F(WriteScenario, AnStlTankAndAMotionTable) {
    fs::copy_file(source_dir / "tests/data/stl/cube_ascii.stl", dir_ / "cube.stl");
    fs::copy_file(source_dir / "scenarios/motion_table_example.csv", dir_ / "motion.csv");
    const std::string text = round_trip(write("stl.toml", R"([run]
duration = 0.5
[tank]
shape = "stl"
mesh = "cube.stl"
[cargo]
mass = 10.0
[cargo.granular]
radius = 0.01
density = 2500.0
law = "hertz_sjkr"
young_modulus = 7e6
poisson_ratio = 0.25
cohesion_energy_density = 12345.5
[motion]
kind = "table"
table = "motion.csv"
)"));
    EXPECT_NE(text.find("mesh = \"" + (dir_ / "cube.stl").string() + "\""), std::string::npos) << text;
}

// a coupled run: every key of [vehicle], [manoeuvre] and [driver] off its default
TEST_F(WriteScenario, EveryKeyOfACoupledRunOffItsDefault) {
    round_trip(write("coupled.toml", R"([run]
name = "coupled"
duration = 3.5
[tank]
shape = "box"
length = 1.0
width = 0.8
height = 0.6
[cargo]
mass = 300.0
[cargo.granular]
radius = 0.04
density = 2500.0
law = "hertz_mindlin"
young_modulus = 2e7
[vehicle]
file = ")" + (source_dir / "models/truck_18t.toml").string() + R"("
timestep = 4e-4
[vehicle.cargo]
mass = 1234.5
centre = [3.1, 0.01, 1.7]
inertia = [100.0, 200.0, 300.0]
products = [1.0, -2.0, 3.0]
[manoeuvre]
kind = "double_lane_change"
entry_speed_kmh = 61.3
time_limit = 3.0
road_friction = 0.65
settle_time = 0.75
run_up = 25.0
lane_offset = 3.25
[driver]
preview_distance = 10.5
proportional_gain = 0.12
integral_gain = 0.01
derivative_gain = 0.03
actuator_time_constant = 0.08
speed_hold = false
speed_gain = 3500.0
speed_integral_gain = 1500.0
max_drive_torque = 9000.0
[output]
frames_per_second = 0.0
)"));
}

// the truck alone: no [tank] nor [cargo]; a braking load case written as its torques; an entry
// speed above entry_speed's 40 m/s, so written in km/h
TEST_F(WriteScenario, TheTruckAloneBraking) {
    const std::string text = round_trip(write("truck.toml", R"([run]
duration = 2.0
[vehicle]
file = ")" + (source_dir / "models/truck_18t.toml").string() + R"("
[manoeuvre]
kind = "braking"
entry_speed_kmh = 147.3
load_case = 2
brake_start_time = 0.3
standstill_speed = 0.1
)"));
    EXPECT_EQ(text.find("[tank]"), std::string::npos) << text;
    EXPECT_NE(text.find("entry_speed_kmh = "), std::string::npos) << text;
}

}  // namespace
}  // namespace cargodyn::scenario
