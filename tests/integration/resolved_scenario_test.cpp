// Provenance: a run's scenario.resolved.toml, given to `cargodyn run` again, gives the same run.
// Reference: the first run. Tolerance: none. The rerun settles afresh (its own cache folder), so
// the resolved file must carry every input of the settling as well as of the run; the CSV files
// and the checkpoints must be byte-identical, summary.json equal but for what says when, where
// and from which file it ran (wall times, stage shares, the scenario path, the provenance). The
// resolved file of the rerun is the same text (resolving is idempotent). And summary.json's
// provenance names each file the scenario read with its FNV-1a hash.
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <sstream>
#include <string>
#include <vector>

namespace cargodyn {
namespace {

namespace fs = std::filesystem;
using testing_support::read_file;
using testing_support::run_cli;

/// summary.json without the lines of the run's circumstances: the keys in `dropped` (a line each)
/// and the objects "stage_shares" and "provenance" (a line each, or a block to its closing brace).
std::string summary_without_circumstances(const std::string& text) {
    const std::vector<std::string> dropped = {"\"scenario\":", "\"wall_time_s\":", "\"us_per_particle_step\":",
                                              "\"stage_shares\":", "\"provenance\":"};
    std::istringstream lines(text);
    std::string out, line;
    int depth = 0;  // inside a dropped block: its brace depth
    while (std::getline(lines, line)) {
        if (depth > 0) {
            for (const char c : line) depth += c == '{' ? 1 : c == '}' ? -1 : 0;
            continue;
        }
        bool drop = false;
        for (const auto& key : dropped)
            if (line.find(key) != std::string::npos) drop = true;
        if (!drop) {
            out += line + "\n";
            continue;
        }
        for (const char c : line) depth += c == '{' ? 1 : c == '}' ? -1 : 0;
    }
    return out;
}

class ResolvedScenario : public testing_support::CliTest {
protected:
    /// Run `scenario`, then its resolved file with a fresh settled-state cache; compare `files`.
    void expect_rerun_identical(const fs::path& scenario, const std::vector<std::string>& files) const {
        const auto first = dir_ / "first", second = dir_ / "second";
        const auto r1 = run_cli("run -q " + scenario.string() + " -o " + first.string());
        ASSERT_EQ(r1.exit_code, 0) << r1.output;
        ASSERT_TRUE(fs::exists(first / "scenario.resolved.toml"));
        ::setenv("CARGODYN_CACHE_DIR", (dir_ / "cache_of_the_rerun").c_str(), 1);
        const auto r2 = run_cli("run -q " + (first / "scenario.resolved.toml").string() + " -o " + second.string());
        ASSERT_EQ(r2.exit_code, 0) << r2.output << read_file(first / "scenario.resolved.toml");
        for (const auto& name : files) {
            ASSERT_TRUE(fs::exists(first / name)) << name;
            EXPECT_TRUE(read_file(first / name) == read_file(second / name)) << name << " differs";
        }
        const std::string a = summary_without_circumstances(read_file(first / "summary.json"));
        EXPECT_EQ(a, summary_without_circumstances(read_file(second / "summary.json")));
        EXPECT_NE(a.find("\"name\""), std::string::npos) << "the comparison kept the results: " << a;
        EXPECT_EQ(read_file(first / "scenario.resolved.toml"), read_file(second / "scenario.resolved.toml"));
    }
};

TEST_F(ResolvedScenario, AGranularRunAgainGivesTheSameBits) {
    const auto file = write("granular.toml", R"([run]
name = "granular"
duration = 0.1
seed = 7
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
friction = 0.3
rolling_friction = 0.01
[settling]
max_time = 0.3
[motion]
kind = "sine"
amplitude = [0.003, 0.001, 0.0]
frequency = 3.3
[output]
frames_per_second = 20.0
figures = false
csv_precision = 17
)");
    expect_rerun_identical(file, {"timeseries.csv", "settled.ckpt", "final.ckpt", "settle.json"});
}

TEST_F(ResolvedScenario, ALiquidRunAgainGivesTheSameBits) {
    const auto file = write("liquid.toml", R"([run]
name = "liquid"
duration = 0.05
[tank]
shape = "box"
length = 0.2
width = 0.06
height = 0.12
[cargo]
model = "liquid"
fill_fraction = 0.5
[cargo.liquid]
spacing = 0.01
speed_of_sound = 10.0
[settling]
max_time = 0.1
[motion]
kind = "roll_sine"
roll_amplitude_deg = 3.7
frequency = 1.3
[output]
frames_per_second = 0.0
figures = false
csv_precision = 17
)");
    expect_rerun_identical(file, {"timeseries.csv", "settle.json"});
}

// the truck braking with about 450 spheres (coupled_cli_test.cpp's scene), shorter
TEST_F(ResolvedScenario, ACoupledRunAgainGivesTheSameBits) {
    const auto file = write("coupled.toml", R"([run]
name = "coupled"
duration = 0.3
[tank]
shape = "box"
length = 1.0
width = 0.8
height = 0.6
[cargo]
model = "granular"
mass = 300.0
[cargo.granular]
radius = 0.04
density = 2500.0
law = "hertz_mindlin"
young_modulus = 2e7
friction = 0.5
wall_friction = 0.4
[settling]
max_time = 1.0
[vehicle]
file = ")" + std::string(CARGODYN_SOURCE_DIR) + R"(/models/truck_18t.toml"
[manoeuvre]
kind = "braking"
entry_speed_kmh = 40.0
load_case = 3
brake_start_time = 0.1
[coupling]
exchange_interval = 0.001
[output]
frames_per_second = 0.0
samples_per_second = 200.0
figures = false
csv_precision = 17
)");
    expect_rerun_identical(file, {"timeseries.csv", "cargo_wrench.csv", "settled.ckpt", "settle.json"});
}

// summary.json's provenance: the scenario and each file it names, with the FNV-1a hash of its bytes
TEST_F(ResolvedScenario, TheProvenanceHashesEveryFileTheScenarioNames) {
    write("motion.csv", "time,x,y,z,roll,pitch,yaw\n0,0,0,0,0,0,0\n0.5,0.01,0,0,0,0,0\n1,0,0,0,0,0,0\n");
    const auto file = write("table.toml", R"([run]
duration = 0.02
[tank]
shape = "box"
length = 0.1
width = 0.06
height = 0.06
[cargo]
fill_fraction = 0.3
[cargo.granular]
radius = 0.005
density = 2500.0
law = "hertz_mindlin"
young_modulus = 5e6
[settling]
max_time = 0.2
[motion]
kind = "table"
table = "motion.csv"
[output]
frames_per_second = 0.0
figures = false
)");
    const auto out = dir_ / "out";
    const auto r = run_cli("run -q " + file.string() + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string summary = read_file(out / "summary.json");
    // FNV-1a 64 of the bytes, computed here independently
    const auto fnv = [](const std::string& bytes) {
        std::uint64_t h = 1469598103934665603ull;
        for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
        return fmt::format("{:016x}", h);
    };
    for (const auto& named : {file, dir_ / "motion.csv"})
        EXPECT_NE(summary.find("\"" + named.string() + "\": \"" + fnv(read_file(named)) + "\""), std::string::npos)
            << named << "\n" << summary;
    EXPECT_NE(read_file(out / "scenario.resolved.toml").find("table = \"" + (dir_ / "motion.csv").string() + "\""),
              std::string::npos);
}

}  // namespace
}  // namespace cargodyn
