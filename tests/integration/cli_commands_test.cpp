// Smoke tests of the commands no other test runs end to end: `run` of the truck alone, `settle`,
// `report`, and the progress output (on stderr, with an ETA; none under -q).
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>

namespace cargodyn {
namespace {

namespace fs = std::filesystem;
using testing_support::read_file;
using testing_support::run_cli;

/// A small cargo alone: about 140 spheres in a 10 cm box pushed along x; `duration` [s].
std::string cargo_scenario(const std::string& duration, bool figures = false) {
    return R"([run]
name = "tiny"
duration = )" + duration + R"(
[tank]
shape = "box"
length = 0.1
width = 0.06
height = 0.06
[cargo]
model = "granular"
fill_fraction = 0.4
[cargo.granular]
radius = 0.005
density = 2500.0
law = "hertz_mindlin"
young_modulus = 5e6
[settling]
max_time = 0.3
[motion]
kind = "constant_acceleration"
acceleration = [-3.0, 0.0, 0.0]
[output]
frames_per_second = 0.0
samples_per_second = 100.0
figures = )" + (figures ? "true" : "false") + "\n";
}

using CliCommands = testing_support::CliTest;

// the truck alone, its load part of the vehicle model: the vehicle results, and its resolved
// scenario gives the same time series
TEST_F(CliCommands, TheTruckAloneRunWritesItsResults) {
    const auto file = write("truck.toml", R"([run]
name = "truck"
duration = 1.0
[vehicle]
file = ")" + std::string(CARGODYN_SOURCE_DIR) + R"(/models/truck_18t.toml"
[manoeuvre]
kind = "braking"
entry_speed_kmh = 40.0
load_case = 2
brake_start_time = 0.2
settle_time = 0.5
[output]
samples_per_second = 200.0
figures = false
csv_precision = 17
)");
    const auto out = dir_ / "out";
    const auto r = run_cli("run " + file.string() + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("results in " + out.string()), std::string::npos) << r.output;
    for (const char* name : {"timeseries.csv", "summary.json", "truck.xml", "scenario.resolved.toml"})
        EXPECT_TRUE(fs::exists(out / name)) << name;
    EXPECT_FALSE(fs::exists(out / "settle.json")) << "nothing settles in a truck-alone run";
    const std::string summary = read_file(out / "summary.json");
    EXPECT_NE(summary.find("\"manoeuvre\": \"braking\""), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"provenance\""), std::string::npos) << summary;
    EXPECT_NE(summary.find("truck_18t.toml"), std::string::npos) << "the vehicle file is hashed: " << summary;
    // 1 s at 200 rows per second: the header and 200 or 201 rows
    const std::string series = read_file(out / "timeseries.csv");
    const auto rows = std::count(series.begin(), series.end(), '\n');
    EXPECT_GE(rows, 200);
    EXPECT_LE(rows, 202);

    const auto again = dir_ / "again";
    const auto r2 = run_cli("run -q " + (out / "scenario.resolved.toml").string() + " -o " + again.string());
    ASSERT_EQ(r2.exit_code, 0) << r2.output;
    EXPECT_TRUE(read_file(again / "timeseries.csv") == series) << "the resolved scenario ran otherwise";
}

TEST_F(CliCommands, SettleWritesTheSettledState) {
    const auto out = dir_ / "settled";
    const auto r = run_cli("settle " + write("tiny.toml", cargo_scenario("0.05")).string() + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("settled state written to " + out.string() + "/settled.ckpt"), std::string::npos)
        << r.output;
    for (const char* name : {"settled.ckpt", "settle.json", "tank.vtp", "scenario.resolved.toml"})
        EXPECT_TRUE(fs::exists(out / name)) << name;
    EXPECT_FALSE(fs::exists(out / "timeseries.csv")) << "settle does not run the motion";
    EXPECT_NE(read_file(out / "settle.json").find("\"settling_converged\": true"), std::string::npos)
        << read_file(out / "settle.json");

    // the checkpoint starts a run that does not settle again
    std::string text = cargo_scenario("0.05");
    text.replace(text.find("fill_fraction = 0.4"), 19,
                 "fill_fraction = 0.4\ncheckpoint = \"" + (out / "settled.ckpt").string() + "\"");
    const auto from = write("from.toml", text);
    const auto run = dir_ / "run";
    ASSERT_EQ(run_cli("run -q " + from.string() + " -o " + run.string()).exit_code, 0);
    EXPECT_NE(read_file(run / "summary.json").find("\"from_checkpoint\": true"), std::string::npos);
}

TEST_F(CliCommands, ReportDrawsTheFiguresOfFinishedRuns) {
    const auto a = dir_ / "a", b = dir_ / "b";
    const auto file = write("tiny.toml", cargo_scenario("0.05"));
    ASSERT_EQ(run_cli("run -q " + file.string() + " -o " + a.string()).exit_code, 0);
    ASSERT_EQ(run_cli("run -q " + file.string() + " -o " + b.string()).exit_code, 0);
    ASSERT_FALSE(fs::exists(a / "figures")) << "figures = false draws none";
    const auto r = run_cli("report -q " + a.string() + " " + b.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const auto& d : {a, b}) {
        EXPECT_TRUE(fs::exists(d / "figures" / "cargo_force.png")) << d;
        EXPECT_GT(fs::file_size(d / "figures" / "cargo_force.png"), 1000u) << d;
    }
    // a folder that is not a run: a clear error naming it
    const auto bad = run_cli("report " + dir_.string());
    EXPECT_EQ(bad.exit_code, 3) << bad.output;
    EXPECT_NE(bad.output.find(dir_.string() + ": not a run directory"), std::string::npos) << bad.output;
}

// Progress starts after 2 s of a run (core/progress.hpp): the run is made about 4 s long on
// this machine, timed by a short run first (its "N steps in X s" line)
TEST_F(CliCommands, QuietPrintsNoProgressTheDefaultPrintsAnEta) {
    const auto probe = run_cli("run -j 1 " + write("probe.toml", cargo_scenario("2.0")).string() + " -o " +
                               (dir_ / "probe").string());
    ASSERT_EQ(probe.exit_code, 0) << probe.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(probe.output, m, std::regex("steps in ([0-9.]+) s"))) << probe.output;
    const double seconds_per_simulated = std::max(std::stod(m[1]), 0.05) / 2.0;
    const double duration = std::clamp(4.0 / seconds_per_simulated, 8.0, 200.0);
    const auto file = write("long.toml", cargo_scenario(std::to_string(duration)));
    const auto loud = run_cli("run -j 1 " + file.string() + " -o " + (dir_ / "loud").string());
    ASSERT_EQ(loud.exit_code, 0) << loud.output;
    EXPECT_NE(loud.output.find("running "), std::string::npos) << loud.output;
    EXPECT_NE(loud.output.find(" %  "), std::string::npos) << loud.output;
    EXPECT_NE(loud.output.find("ETA "), std::string::npos) << loud.output;
    EXPECT_NE(loud.output.find("100.0 %  done in "), std::string::npos) << loud.output;
    EXPECT_NE(loud.output.find("results in "), std::string::npos) << loud.output;

    const auto quiet = run_cli("run -q -j 1 " + file.string() + " -o " + (dir_ / "quiet").string());
    ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
    EXPECT_EQ(quiet.output, "") << "-q prints nothing";
}

}  // namespace
}  // namespace cargodyn
