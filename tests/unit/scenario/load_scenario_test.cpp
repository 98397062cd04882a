// load_scenario: the shipped scenarios load, and each kind of mistake in a file gives a
// ScenarioError that names the file, the line and the key (house-style B.8).

#include "cargodyn/scenario/load_scenario.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/scenario/table_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <unistd.h>

namespace cargodyn::scenario {
namespace {

const std::filesystem::path scenarios_dir =
    std::filesystem::path(CARGODYN_SOURCE_DIR) / "scenarios";

/// A valid cargo-only scenario; tests replace one line of it to make it invalid.
const std::string valid_text = R"([run]
duration = 1.0

[tank]
shape = "box"
length = 1.0
width = 0.5
height = 0.5

[cargo]
fill_fraction = 0.5

[cargo.granular]
radius = 0.01
density = 2500.0
law = "hertz_mindlin"
young_modulus = 5e6

[motion]
kind = "rest"
)";

/// Scenario files written into a fresh temporary folder, removed at the end of the test.
class ScenarioFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("cargodyn_scenario_test_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    std::filesystem::path write(const std::string& name, const std::string& text) const {
        const std::filesystem::path p = dir_ / name;
        std::ofstream(p) << text;
        return p;
    }

    /// The valid text with the first occurrence of `from` replaced by `to`.
    static std::string edited(const std::string& from, const std::string& to) {
        std::string s = valid_text;
        const auto at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return s.replace(at, from.size(), to);
    }

    /// The message of the ScenarioError thrown for `text`; fails the test when none is thrown.
    std::string error_for(const std::string& text) const {
        const std::filesystem::path file = write("bad.toml", text);
        try {
            load_scenario(file);
        } catch (const ScenarioError& e) {
            return e.what();
        }
        ADD_FAILURE() << "no ScenarioError for:\n" << text;
        return "";
    }

    std::filesystem::path dir_;
};

/// True when `message` contains `part`; printed in full when not.
::testing::AssertionResult mentions(const std::string& message, const std::string& part) {
    if (message.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << part << "' not in: " << message;
}

TEST(LoadScenario, DemoBrakingScenarioLoads) {
    const Scenario s = load_scenario(scenarios_dir / "demo_braking_granular.toml");

    EXPECT_EQ(s.tank.shape, TankShape::box);
    EXPECT_DOUBLE_EQ(s.tank.length, 1.0);
    EXPECT_EQ(s.tank.compartments, 1);
    EXPECT_DOUBLE_EQ(*s.cargo.fill_fraction, 0.5);
    EXPECT_FALSE(s.cargo.mass);
    EXPECT_EQ(s.cargo.granular.law, "hertz_mindlin");
    const auto& hertz = std::get<dem::HertzMindlin::Parameters>(s.cargo.granular.law_parameters);
    EXPECT_DOUBLE_EQ(hertz.young_modulus, 5e6);
    EXPECT_DOUBLE_EQ(hertz.poisson_ratio, 0.3);
    EXPECT_DOUBLE_EQ(s.cargo.granular.restitution, 0.5);
    EXPECT_DOUBLE_EQ(s.cargo.granular.friction, 0.5);
    EXPECT_DOUBLE_EQ(s.cargo.granular.density, 2500.0);
    EXPECT_DOUBLE_EQ(s.settling.max_time, 2.0);
    ASSERT_TRUE(s.motion);
    EXPECT_EQ(s.motion->kind, MotionKind::constant_acceleration);
    EXPECT_DOUBLE_EQ(s.motion->acceleration[0], -5.0);
    EXPECT_DOUBLE_EQ(s.run.duration, 2.0);
    EXPECT_DOUBLE_EQ(s.output.frames_per_second, 20.0);
    EXPECT_FALSE(s.has_vehicle);
}

TEST(LoadScenario, EveryShippedCargoScenarioLoads) {
    int loaded = 0;
    for (const auto& entry : std::filesystem::directory_iterator(scenarios_dir)) {
        if (entry.path().extension() != ".toml") continue;
        const toml::table root = parse_toml_file(entry.path());
        if (root.contains("vehicle")) continue;
        EXPECT_NO_THROW(load_scenario(entry.path())) << entry.path();
        ++loaded;
    }
    EXPECT_GE(loaded, 5);
}

TEST(LoadScenario, ExampleMotionsReadTheirKeys) {
    const Scenario roll = load_scenario(scenarios_dir / "roll_sine_cylinder.toml");
    EXPECT_EQ(roll.motion->kind, MotionKind::roll_sine);
    EXPECT_NEAR(roll.motion->roll_amplitude, 5.0 * std::numbers::pi / 180.0, 1e-15);
    EXPECT_EQ(roll.tank.shape, TankShape::cylinder);
    EXPECT_EQ(roll.tank.compartments, 2);

    const Scenario table = load_scenario(scenarios_dir / "table_motion_granular.toml");
    EXPECT_EQ(table.motion->kind, MotionKind::table);
    EXPECT_TRUE(std::filesystem::exists(table.motion->table));
    EXPECT_EQ(table.motion->table.filename(), "motion_table_example.csv");
}

TEST_F(ScenarioFiles, MisspeltKeyIsRejectedWithLineAndKey) {
    const std::string m = error_for(edited("radius = 0.01", "radus = 0.01"));
    EXPECT_TRUE(mentions(m, "bad.toml:14"));
    EXPECT_TRUE(mentions(m, "unknown key 'cargo.granular.radus'"));
}

TEST_F(ScenarioFiles, WrongTypeNamesExpectedAndFound) {
    const std::string m = error_for(edited("radius = 0.01", "radius = \"big\""));
    EXPECT_TRUE(mentions(m, "bad.toml:14"));
    EXPECT_TRUE(mentions(m, "'cargo.granular.radius'"));
    EXPECT_TRUE(mentions(m, "expected a number > 0 [m]"));
    EXPECT_TRUE(mentions(m, "found string \"big\""));
}

TEST_F(ScenarioFiles, NegativeRadiusIsOutOfRange) {
    const std::string m = error_for(edited("radius = 0.01", "radius = -0.01"));
    EXPECT_TRUE(mentions(m, "bad.toml:14"));
    EXPECT_TRUE(mentions(m, "'cargo.granular.radius'"));
    EXPECT_TRUE(mentions(m, "found -0.01"));
}

TEST_F(ScenarioFiles, MissingMeshFileNamesTheResolvedPath) {
    const std::string m =
        error_for(edited("shape = \"box\"\nlength = 1.0\nwidth = 0.5\nheight = 0.5",
                         "shape = \"stl\"\nmesh = \"meshes/tank.stl\""));
    EXPECT_TRUE(mentions(m, "bad.toml:6"));
    EXPECT_TRUE(mentions(m, "'tank.mesh'"));
    EXPECT_TRUE(mentions(m, "file not found"));
    EXPECT_TRUE(mentions(m, (dir_ / "meshes" / "tank.stl").string()));
}

TEST_F(ScenarioFiles, ExistingMeshFileIsAccepted) {
    std::filesystem::create_directories(dir_ / "meshes");
    write("meshes/tank.stl", "solid tank\nendsolid tank\n");
    const std::filesystem::path file =
        write("good.toml", edited("shape = \"box\"\nlength = 1.0\nwidth = 0.5\nheight = 0.5",
                                  "shape = \"stl\"\nmesh = \"meshes/tank.stl\""));
    const Scenario s = load_scenario(file);
    EXPECT_EQ(s.tank.shape, TankShape::stl);
    EXPECT_EQ(s.tank.mesh, (dir_ / "meshes" / "tank.stl").lexically_normal());
}

TEST_F(ScenarioFiles, MissingRequiredKeyIsNamed) {
    const std::string m = error_for(edited("density = 2500.0\n", ""));
    EXPECT_TRUE(mentions(m, "bad.toml:13"));  // the table's header line
    EXPECT_TRUE(mentions(m, "'cargo.granular.density'"));
    EXPECT_TRUE(mentions(m, "the key is required"));
}

TEST_F(ScenarioFiles, BadKeywordListsTheValidOnes) {
    const std::string m = error_for(edited("law = \"hertz_mindlin\"", "law = \"hertz\""));
    EXPECT_TRUE(mentions(m, "bad.toml:16"));
    EXPECT_TRUE(mentions(m, "'cargo.granular.law'"));
    EXPECT_TRUE(mentions(m, "\"linear_spring_dashpot\", \"hertz_mindlin\""));
    EXPECT_TRUE(mentions(m, "found string \"hertz\""));
}

TEST_F(ScenarioFiles, FillFractionAndMassTogetherAreRejected) {
    const std::string m =
        error_for(edited("fill_fraction = 0.5", "fill_fraction = 0.5\nmass = 10.0"));
    EXPECT_TRUE(mentions(m, "bad.toml:12"));
    EXPECT_TRUE(mentions(m, "'cargo.mass'"));
    EXPECT_TRUE(mentions(m, "only one of 'cargo.fill_fraction' and 'cargo.mass'"));
}

TEST_F(ScenarioFiles, NeitherFillFractionNorMassIsRejected) {
    const std::string m = error_for(edited("fill_fraction = 0.5\n", ""));
    EXPECT_TRUE(mentions(m, "bad.toml:10"));
    EXPECT_TRUE(mentions(m, "found neither"));
}

TEST_F(ScenarioFiles, KeyOfAnotherMotionKindIsRejected) {
    const std::string m = error_for(edited("kind = \"rest\"", "kind = \"rest\"\nfrequency = 2.0"));
    EXPECT_TRUE(mentions(m, "bad.toml:21"));
    EXPECT_TRUE(mentions(m, "'motion.frequency'"));
    EXPECT_TRUE(mentions(m, "kind = \"rest\""));
}

TEST_F(ScenarioFiles, KeyOfAnotherLawIsRejected) {
    const std::string m = error_for(edited("young_modulus = 5e6", "normal_stiffness = 1e5"));
    EXPECT_TRUE(mentions(m, "'cargo.granular.normal_stiffness'"));
    EXPECT_TRUE(mentions(m, "law = \"hertz_mindlin\""));
}

TEST_F(ScenarioFiles, TheCohesiveLawReadsItsOwnParameters) {
    const Scenario s = load_scenario(write("sjkr.toml", edited("law = \"hertz_mindlin\"", "law = \"hertz_sjkr\"\ncohesion_energy_density = 2e5")));
    EXPECT_EQ(s.cargo.granular.law, "hertz_sjkr");
    const auto& p = std::get<dem::HertzSjkr::Parameters>(s.cargo.granular.law_parameters);
    EXPECT_DOUBLE_EQ(p.young_modulus, 5e6);
    EXPECT_DOUBLE_EQ(p.cohesion_energy_density, 2e5);
    // a key of the cohesive law in a cohesionless one is an error naming the law it belongs to
    const std::string m = error_for(edited("young_modulus = 5e6", "young_modulus = 5e6\ncohesion_energy_density = 2e5"));
    EXPECT_TRUE(mentions(m, "'cargo.granular.cohesion_energy_density'"));
    EXPECT_TRUE(mentions(m, "law = \"hertz_sjkr\"")) << m;
    // and the cohesive law requires it
    const std::string missing = error_for(edited("law = \"hertz_mindlin\"", "law = \"hertz_sjkr\""));
    EXPECT_TRUE(mentions(missing, "cohesion_energy_density")) << missing;
}

TEST_F(ScenarioFiles, UnknownTableListsTheValidOnes) {
    const std::string m = error_for(valid_text + "\n[extras]\nx = 1\n");
    EXPECT_TRUE(mentions(m, "bad.toml:22"));
    EXPECT_TRUE(mentions(m, "unknown table 'extras'"));
    EXPECT_TRUE(mentions(m, "[run], [tank], [cargo], [settling], [motion], [output]"));
}

TEST_F(ScenarioFiles, MissingMotionIsRejectedWithoutVehicle) {
    const std::string m = error_for(edited("[motion]\nkind = \"rest\"\n", ""));
    EXPECT_TRUE(mentions(m, "missing table [motion]"));
}

// one file, read once: the vehicle side's tables come back in the same Scenario
TEST_F(ScenarioFiles, VehicleTablesAreReadFromTheSameFile) {
    const std::string vehicle = "[vehicle]\nfile = \"" CARGODYN_SOURCE_DIR "/models/truck_18t.toml\"\n\n[manoeuvre]\n"
                                "kind = \"braking\"\nentry_speed_kmh = 60.0\nload_case = 2\n";
    const std::filesystem::path file = write("coupled.toml", edited("[motion]\nkind = \"rest\"\n", vehicle));
    const Scenario s = load_scenario(file);
    EXPECT_TRUE(s.has_vehicle);
    EXPECT_FALSE(s.motion);
    EXPECT_EQ(s.vehicle_tables, (std::vector<std::string>{"vehicle", "manoeuvre"}));
    ASSERT_TRUE(s.vehicle);
    EXPECT_EQ(s.vehicle->manoeuvre.kind, vehicle::ManoeuvreKind::braking);
    EXPECT_NEAR(s.vehicle->manoeuvre.entry_speed, 60.0 / 3.6, 1e-12);
    EXPECT_EQ(s.vehicle->manoeuvre.brake_torque, vehicle::brake_load_case(2));
    // [output] is read once for every run: the vehicle side has the same precision and a
    // vehicle run's own default sample rate
    EXPECT_EQ(s.vehicle->csv_precision, s.output.csv_precision);
    EXPECT_DOUBLE_EQ(s.vehicle->manoeuvre.sample_rate, 500.0);
    ASSERT_TRUE(s.coupling);
    EXPECT_DOUBLE_EQ(s.coupling->exchange_interval, 1e-3);
}

// the brake balance moves the load case's total torque between the axles; with explicit torques
// it would say the same twice, and is rejected
TEST_F(ScenarioFiles, BrakeFrontShareSplitsTheLoadCasesTotalTorque) {
    const std::string vehicle = "[vehicle]\nfile = \"" CARGODYN_SOURCE_DIR "/models/truck_18t.toml\"\n\n[manoeuvre]\n"
                                "kind = \"braking\"\nentry_speed_kmh = 60.0\nload_case = 3\nbrake_front_share = 0.5\n";
    const Scenario s = load_scenario(write("share.toml", edited("[motion]\nkind = \"rest\"\n", vehicle)));
    const auto lc3 = vehicle::brake_load_case(3);
    const double total = lc3[0] + lc3[1];
    EXPECT_DOUBLE_EQ(s.vehicle->manoeuvre.brake_torque[0], 0.5 * total);
    EXPECT_DOUBLE_EQ(s.vehicle->manoeuvre.brake_torque[1], 0.5 * total);
    std::string both = vehicle;
    both.replace(both.find("load_case = 3"), 13, "brake_torque_front = 1000.0\nbrake_torque_rear = 500.0");
    const std::string m = error_for(edited("[motion]\nkind = \"rest\"\n", both));
    EXPECT_TRUE(mentions(m, "brake_front_share only with load_case")) << m;
    std::string out_of_range = vehicle;
    out_of_range.replace(out_of_range.find("= 0.5"), 5, "= 1.5");
    EXPECT_TRUE(mentions(error_for(edited("[motion]\nkind = \"rest\"\n", out_of_range)), "brake_front_share"));
}

TEST_F(ScenarioFiles, VehicleRunMayCarryItsLoadInTheVehicleModel) {
    const std::filesystem::path file = write(
        "rigid.toml", "[run]\nduration = 5.0\n\n[vehicle]\nfile = \"" CARGODYN_SOURCE_DIR
                      "/models/truck_18t.toml\"\n\n[manoeuvre]\nkind = \"straight\"\nentry_speed = 10.0\n");
    const Scenario s = load_scenario(file);
    EXPECT_TRUE(s.has_vehicle);
    EXPECT_FALSE(s.has_cargo);
    EXPECT_EQ(s.vehicle_tables, (std::vector<std::string>{"vehicle", "manoeuvre"}));
    ASSERT_TRUE(s.vehicle);
    EXPECT_DOUBLE_EQ(s.vehicle->manoeuvre.time_limit, 5.0);
}

TEST_F(ScenarioFiles, AVehicleWithoutAManoeuvreFailsWhenLoaded) {
    const std::string m = error_for("[run]\nduration = 5.0\n\n[vehicle]\nfile = \"" CARGODYN_SOURCE_DIR
                                    "/models/truck_18t.toml\"\n");
    EXPECT_TRUE(mentions(m, "manoeuvre")) << m;
}

TEST_F(ScenarioFiles, TankWithoutCargoIsRejectedInAVehicleRun) {
    const std::string m = error_for(
        "[run]\nduration = 5.0\n\n[tank]\nshape = \"box\"\nlength = 1\nwidth = 1\nheight = "
        "1\n\n[vehicle]\nfile = \"truck.toml\"\n");
    EXPECT_TRUE(mentions(m, "missing table [cargo]"));
}

TEST_F(ScenarioFiles, CargoOnlyRunWithoutTankIsRejected) {
    const std::string m = error_for("[run]\nduration = 5.0\n\n[motion]\nkind = \"rest\"\n");
    EXPECT_TRUE(mentions(m, "missing table [tank]"));
}

TEST_F(ScenarioFiles, MotionAndVehicleTogetherAreRejected) {
    const std::string m = error_for(valid_text + "\n[vehicle]\nfile = \"truck.toml\"\n");
    EXPECT_TRUE(mentions(m, "either [motion]"));
}

TEST_F(ScenarioFiles, CompartmentsOutsideOneToSixteenAreRejected) {
    const std::string m = error_for(edited("height = 0.5", "height = 0.5\ncompartments = 17"));
    EXPECT_TRUE(mentions(m, "'tank.compartments'"));
    EXPECT_TRUE(mentions(m, "an integer in [1, 16]"));
}

TEST_F(ScenarioFiles, BaffleThickerThanCompartmentIsRejected) {
    const std::string m =
        error_for(edited("height = 0.5", "height = 0.5\ncompartments = 4\nbaffle_thickness = 0.3"));
    EXPECT_TRUE(mentions(m, "'tank.baffle_thickness'"));
    EXPECT_TRUE(mentions(m, "less than the interior length of a compartment, 0.025 m"));
}

TEST_F(ScenarioFiles, PoissonRatioOfOneHalfIsRejected) {
    const std::string m =
        error_for(edited("young_modulus = 5e6", "young_modulus = 5e6\npoisson_ratio = 0.5"));
    EXPECT_TRUE(mentions(m, "'cargo.granular.poisson_ratio'"));
    EXPECT_TRUE(mentions(m, "[0, 0.5)"));
}

TEST_F(ScenarioFiles, ZeroRestitutionIsRejected) {
    const std::string m =
        error_for(edited("young_modulus = 5e6", "young_modulus = 5e6\nrestitution = 0"));
    EXPECT_TRUE(mentions(m, "'cargo.granular.restitution'"));
    EXPECT_TRUE(mentions(m, "(0, 1]"));
}

TEST_F(ScenarioFiles, MissingMotionTableFileIsRejected) {
    const std::string m =
        error_for(edited("kind = \"rest\"", "kind = \"table\"\ntable = \"m.csv\""));
    EXPECT_TRUE(mentions(m, "bad.toml:21"));
    EXPECT_TRUE(mentions(m, "'motion.table'"));
    EXPECT_TRUE(mentions(m, "file not found"));
}

TEST_F(ScenarioFiles, RollAmplitudeIsConvertedToRadians) {
    const std::filesystem::path file =
        write("roll.toml", edited("kind = \"rest\"",
                                  "kind = \"roll_sine\"\nroll_amplitude_deg = 90\n"
                                  "frequency = 1"));
    const Scenario s = load_scenario(file);
    EXPECT_NEAR(s.motion->roll_amplitude, std::numbers::pi / 2.0, 1e-15);
}

TEST_F(ScenarioFiles, ParticleLargerThanTankIsRejected) {
    const std::string m = error_for(edited("radius = 0.01", "radius = 0.3"));
    EXPECT_TRUE(mentions(m, "'cargo.granular.radius'"));
    EXPECT_TRUE(mentions(m, "smallest tank or compartment dimension 0.5 m"));
}

TEST_F(ScenarioFiles, TomlSyntaxErrorGivesLineAndColumn) {
    const std::string m = error_for(edited("duration = 1.0", "duration = = 1.0"));
    EXPECT_TRUE(mentions(m, "bad.toml:2:"));
    EXPECT_TRUE(mentions(m, "TOML syntax error"));
}

}  // namespace
}  // namespace cargodyn::scenario
