// Bad vehicle and manoeuvre tables give a clear error: file:line, key, expected and found.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "cargodyn/core/error.hpp"
#include "cargodyn/scenario/vehicle_tables.hpp"

namespace cargodyn::scenario {
namespace {

namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / "cargodyn_vehicle_tables_test";
    fs::create_directories(dir);
    const fs::path file = dir / name;
    std::ofstream(file) << text;
    return file;
}

std::string vehicle_file_text() {
    std::ifstream in(CARGODYN_SOURCE_DIR "/models/truck_18t.toml");
    return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The message of the ScenarioError thrown by f (fails the test if none is thrown).
template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const ScenarioError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no ScenarioError";
    return "";
}

std::string scenario_with(const std::string& manoeuvre) {
    return "[vehicle]\nfile = \"" CARGODYN_SOURCE_DIR "/models/truck_18t.toml\"\n\n[manoeuvre]\n" +
           manoeuvre;
}

TEST(VehicleTables, ShippedFilesLoad) {
    const auto t = load_truck_parameters(CARGODYN_SOURCE_DIR "/models/truck_18t.toml");
    EXPECT_NEAR(vehicle::total_mass(t), 18000.0, 1.0);
    EXPECT_NEAR(vehicle::wheelbase(t), 4.8, 1e-12);
    for (const char* s : {"vehicle_braking_lc1_rigid", "vehicle_braking_lc2_rigid",
                          "vehicle_braking_lc3_rigid", "vehicle_lane_change_15_rigid",
                          "vehicle_lane_change_17_5_rigid"}) {
        const fs::path file = fs::path(CARGODYN_SOURCE_DIR) / "scenarios" / (std::string(s) + ".toml");
        EXPECT_TRUE(is_vehicle_scenario(file)) << s;
        EXPECT_NO_THROW(load_vehicle_scenario(file)) << s;
    }
    const auto lc3 = load_vehicle_scenario(CARGODYN_SOURCE_DIR "/scenarios/vehicle_braking_lc3_rigid.toml");
    EXPECT_EQ(lc3.manoeuvre.brake_torque[0], 16000.0);
    EXPECT_EQ(lc3.manoeuvre.brake_torque[1], 8000.0);
}

TEST(VehicleTables, NegativeMassNamesFileLineKeyExpectedAndFound) {
    std::string text = vehicle_file_text();
    const std::string key = "mass = 3000.0";
    text.replace(text.find(key), key.size(), "mass = -3000.0");
    const fs::path file = write("negative_mass.toml", text);
    const std::string message = error_of([&] { load_truck_parameters(file); });
    EXPECT_NE(message.find(file.string() + ":"), std::string::npos) << message;
    EXPECT_NE(message.find("frame.front.mass"), std::string::npos) << message;
    EXPECT_NE(message.find("expected a number >= 0"), std::string::npos) << message;
    EXPECT_NE(message.find("-3000"), std::string::npos) << message;
}

TEST(VehicleTables, MissingAndMisspeltKeysAreReported) {
    std::string text = vehicle_file_text();
    const std::string key = "track = 2.0";
    text.replace(text.find(key), key.size(), "trak = 2.0");
    const std::string message = error_of([&] { load_truck_parameters(write("misspelt.toml", text)); });
    EXPECT_NE(message.find("track"), std::string::npos) << message;
}

TEST(VehicleTables, InconsistentVehicleIsReported) {
    std::string text = vehicle_file_text();
    const std::string key = "position_x = -4.8";
    text.replace(text.find(key), key.size(), "position_x = 0.2");
    const std::string message = error_of([&] { load_truck_parameters(write("axles.toml", text)); });
    EXPECT_NE(message.find("ahead of the rear axle"), std::string::npos) << message;
}

TEST(VehicleTables, BadManoeuvreTablesAreReported) {
    struct Case {
        std::string manoeuvre, expected_in_message;
    };
    const Case cases[] = {
        {"kind = \"slalom\"\nentry_speed = 10.0\n", "\"braking\", \"double_lane_change\", \"straight\""},
        {"kind = \"braking\"\nentry_speed = 10.0\nload_case = 4\n", "manoeuvre.load_case"},
        {"kind = \"braking\"\nentry_speed = 10.0\n", "either load_case"},
        {"kind = \"braking\"\nentry_speed = -1.0\nload_case = 1\n", "manoeuvre.entry_speed"},
        {"kind = \"braking\"\nentry_speed = \"fast\"\nload_case = 1\n", "string"},
        {"kind = \"double_lane_change\"\nentry_speed = 15.0\nroad_friction = 0.0\n", "road_friction"},
        {"kind = \"double_lane_change\"\nentry_speed = 15.0\ngate_count = 3\n", "gate_count"},
        // the tilt table's truck stands: an entry speed is not one of its keys
        {"kind = \"tilt_table\"\nentry_speed = 10.0\n", "entry_speed"},
        {"kind = \"tilt_table\"\ntilt_rate_deg_s = 0.0\n", "manoeuvre.tilt_rate_deg_s"},
        {"kind = \"tilt_table\"\nmax_tilt_angle_deg = 75.0\n", "manoeuvre.max_tilt_angle_deg"},
        {"kind = \"tilt_table\"\nlift_threshold = 0.9\n", "manoeuvre.lift_threshold"},
        {"kind = \"steady_state_circle\"\nentry_speed = 8.0\ncircle_radius = 5.0\n", "manoeuvre.circle_radius"},
        {"kind = \"steady_state_circle\"\nentry_speed = 8.0\ngradient_min = 3.0\ngradient_max = 2.0\n",
         "above gradient_min"},
        {"kind = \"steady_state_circle\"\nentry_speed = 8.0\ntilt_rate_deg_s = 1.0\n", "tilt_rate_deg_s"},
    };
    for (const Case& c : cases) {
        const fs::path file = write("bad_manoeuvre.toml", scenario_with(c.manoeuvre));
        const std::string message = error_of([&] { load_vehicle_scenario(file); });
        EXPECT_NE(message.find(c.expected_in_message), std::string::npos) << message;
        EXPECT_NE(message.find(file.string() + ":"), std::string::npos) << message;
    }
}

TEST(VehicleTables, RolloverManoeuvresReadTheirKeys) {
    const auto tilt = load_vehicle_scenario(CARGODYN_SOURCE_DIR "/scenarios/vehicle_tilt_table_rigid.toml");
    EXPECT_EQ(tilt.manoeuvre.kind, vehicle::ManoeuvreKind::tilt_table);
    EXPECT_EQ(tilt.manoeuvre.entry_speed, 0.0);
    EXPECT_NEAR(tilt.manoeuvre.tilt_rate, 0.5 * std::numbers::pi / 180.0, 1e-15);
    EXPECT_EQ(tilt.manoeuvre.road_friction, 1.0);
    const auto circle = load_vehicle_scenario(CARGODYN_SOURCE_DIR "/scenarios/vehicle_steady_circle_rigid.toml");
    EXPECT_EQ(circle.manoeuvre.kind, vehicle::ManoeuvreKind::steady_state_circle);
    EXPECT_EQ(circle.manoeuvre.circle_radius, 100.0);
    EXPECT_EQ(circle.driver.integral_gain, 0.05);
}

// rigid = true, in the vehicle file or in a scenario's [vehicle], makes the truck rigid once
TEST(VehicleTables, RigidOptionStiffensTheTyresOnce) {
    const auto compliant = load_truck_parameters(CARGODYN_SOURCE_DIR "/models/truck_18t.toml");
    std::string text = vehicle_file_text();
    text.replace(text.find("track = 2.0"), 11, "track = 2.0\nrigid = true");
    const fs::path file = write("rigid_truck.toml", text);
    const auto rigid = load_truck_parameters(file);
    EXPECT_TRUE(rigid.rigid);
    EXPECT_EQ(rigid.front_axle.tyre.vertical_stiffness,
              vehicle::rigid_tyre_factor * compliant.front_axle.tyre.vertical_stiffness);
    const fs::path scenario = write("rigid_scenario.toml",
                                    "[vehicle]\nfile = \"" + file.string() + "\"\nrigid = true\n"
                                    "[manoeuvre]\nkind = \"tilt_table\"\n");
    EXPECT_EQ(load_vehicle_scenario(scenario).truck.front_axle.tyre.vertical_stiffness,
              rigid.front_axle.tyre.vertical_stiffness);
}

TEST(VehicleTables, MissingVehicleFileIsReported) {
    const fs::path file = write("no_vehicle.toml",
                                "[vehicle]\nfile = \"nowhere.toml\"\n[manoeuvre]\nkind = \"straight\"\n"
                                "entry_speed = 10.0\n");
    const std::string message = error_of([&] { load_vehicle_scenario(file); });
    EXPECT_NE(message.find("vehicle.file"), std::string::npos) << message;
    EXPECT_NE(message.find("not found"), std::string::npos) << message;
}

TEST(VehicleTables, BadDriverTableIsReported) {
    const fs::path file = write("bad_driver.toml",
                                scenario_with("kind = \"double_lane_change\"\nentry_speed = 15.0\n") +
                                    "\n[driver]\npreview_distance = 0.0\n");
    const std::string message = error_of([&] { load_vehicle_scenario(file); });
    EXPECT_NE(message.find("driver.preview_distance"), std::string::npos) << message;
    EXPECT_NE(message.find("> 0"), std::string::npos) << message;
}

}  // namespace
}  // namespace cargodyn::scenario
