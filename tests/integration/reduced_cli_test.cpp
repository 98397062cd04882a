// The reduced cargo end to end through the program (docs/models/reduced_cargo.md): particle runs
// of a small tank, `cargodyn fit-reduced` on them, and the fitted file read back by a reduced
// run; bad input to both with its message.
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <string>

namespace cargodyn {
namespace {

namespace fs = std::filesystem;
using testing_support::read_file;
using testing_support::run_cli;

class ReducedCli : public testing_support::CliTest {
protected:
    /// About 220 spheres of 4 cm in a 1 m box, accelerated to `acceleration` (a TOML array) over
    /// `ramp` s; `model` and a [cargo.reduced] table vary.
    fs::path bed(const std::string& name, const std::string& acceleration, const std::string& ramp,
                 const std::string& model = "granular", const std::string& reduced = "") const {
        return write(name + ".toml", R"([run]
name = ")" + name + R"("
duration = 1.2
[tank]
shape = "box"
length = 1.0
width = 0.8
height = 0.6
[cargo]
model = ")" + model + R"("
mass = 150.0
[cargo.granular]
radius = 0.04
density = 2500.0
law = "hertz_mindlin"
young_modulus = 2e7
friction = 0.5
wall_friction = 0.4
)" + reduced + R"(
[settling]
max_time = 0.5
[motion]
kind = "constant_acceleration"
acceleration = )" + acceleration + R"(
ramp_time = )" + ramp + R"(
[output]
frames_per_second = 0.0
samples_per_second = 200.0
figures = false
)");
    }
};

// The pipeline: two ramps of the DEM bed, the fit, and a reduced run that reads the fit. The fit
// must explain the particles' wrench better than the defaults do (its head states both).
TEST_F(ReducedCli, FitsTheBedToParticleRunsAndRunsWithTheFit) {
    for (const auto& [name, a, ramp] : {std::tuple{"along", "[-6.0, 0.0, 0.0]", "0.2"},
                                        std::tuple{"across", "[0.0, 6.0, 0.0]", "1.0"}}) {
        const auto r = run_cli("run -q " + bed(name, a, ramp).string() + " -o " + (dir_ / name).string());
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const auto fitted = dir_ / "bed.toml";
    const auto fit = run_cli("fit-reduced " + (dir_ / "along").string() + " " + (dir_ / "across").string() +
                             " -o " + fitted.string());
    ASSERT_EQ(fit.exit_code, 0) << fit.output;
    const std::string text = read_file(fitted);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(text, m, std::regex("residual ([0-9.]+) of the weight with the defaults,\\n# ([0-9.]+) fitted")))
        << text;
    EXPECT_LE(std::stod(m[2]), std::stod(m[1]));
    EXPECT_NE(text.find("kind = \"granular\""), std::string::npos);

    // the report is a liquid's: asked of a granulate, the fit stops before it starts
    const auto report = dir_ / "bed.json";
    const auto refused = run_cli("fit-reduced " + (dir_ / "along").string() + " -o " + (dir_ / "again.toml").string() +
                                 " --report " + report.string());
    EXPECT_NE(refused.exit_code, 0);
    EXPECT_NE(refused.output.find("a report is written for a liquid fit only"), std::string::npos) << refused.output;
    EXPECT_FALSE(fs::exists(report));
    EXPECT_FALSE(fs::exists(dir_ / "again.toml"));

    const auto reduced = bed("reduced", "[-6.0, 0.0, 0.0]", "0.2", "reduced",
                             "[cargo.reduced]\nparameters = \"" + fitted.string() + "\"\n");
    const auto r = run_cli("run -q " + reduced.string() + " -o " + (dir_ / "reduced_run").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string summary = read_file(dir_ / "reduced_run" / "summary.json");
    EXPECT_NE(summary.find("\"reduced\""), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"flowing_fraction\""), std::string::npos) << summary;
}

/// Water 0.3 m deep in the unit-cube STL (tests/data/stl), SPH at 5 cm (about 2,400 particles),
/// accelerated to `acceleration` (along x or y, 0.3 m/s^2); `model` and a [cargo.reduced] table vary.
std::string stl_water(const std::string& name, const std::string& model, const std::string& reduced,
                      const std::string& acceleration = "[0.3, 0.0, 0.0]") {
    return R"([run]
name = ")" + name + R"("
duration = 4.0
[tank]
shape = "stl"
mesh = ")" + std::string(CARGODYN_SOURCE_DIR) + R"(/tests/data/stl/cube_ascii.stl"
[cargo]
model = ")" + model + R"("
fill_fraction = 0.3
[cargo.liquid]
spacing = 0.05
speed_of_sound = 5.0
)" + reduced + R"(
[settling]
max_time = 0.3
min_time = 0.1
[motion]
kind = "constant_acceleration"
acceleration = )" + acceleration + R"(
ramp_time = 0.1
[output]
frames_per_second = 0.0
samples_per_second = 100.0
figures = false
)";
}

// An STL tank has no sloshing theory: the reduced liquid needs a fit, which starts from the box of
// the compartment's bounds. Reference: that box's first mode, w^2 = g (pi/L) tanh(pi h/L) (0.758 Hz
// for L = 1 m, h = 0.3 m); tolerance 10 %: six particle layers resolve the mode that well.
TEST_F(ReducedCli, AnStlTanksLiquidIsFittedAndRunsWithTheFit) {
    testing_support::CliResult r;
    for (const auto& [name, a] : {std::pair{"along", "[0.3, 0.0, 0.0]"}, std::pair{"across", "[0.0, 0.3, 0.0]"}}) {
        const auto particles = write(std::string(name) + ".toml", stl_water(name, "liquid", "", a));
        r = run_cli("run -q " + particles.string() + " -o " + (dir_ / name).string());
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }

    const auto no_fit = write("stl_reduced.toml", stl_water("stl_reduced", "reduced", ""));
    r = run_cli("run -q " + no_fit.string() + " -o " + (dir_ / "no_fit").string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("an STL tank has no sloshing theory"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "no_fit"));

    const auto fitted = dir_ / "stl_fit.toml";
    const auto report = dir_ / "stl_fit.json";
    r = run_cli("fit-reduced --modes 1 " + (dir_ / "along").string() + " " + (dir_ / "across").string() + " -o " +
                fitted.string() + " --report " + report.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string text = read_file(fitted);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(text, m, std::regex("the box of its bounds, no theory\\) [0-9.]+ Hz, [0-9.]+ kg, "
                                                      "[-0-9.]+ m \\(ratios ([0-9.]+), ([0-9.]+)\\)")))
        << text;
    EXPECT_NEAR(std::stod(m[1]), 1.0, 0.10) << text;
    // the report has the same fit: its first direction's first frequency ratio is the head's
    const std::string json = read_file(report);
    std::smatch j;
    ASSERT_TRUE(std::regex_search(json, j, std::regex("\"frequency_ratio\": ([0-9.eE+-]+)"))) << json;
    EXPECT_NEAR(std::stod(j[1]), std::stod(m[1]), 1e-4) << json;
    EXPECT_NE(json.find("\"direction\": \"along\""), std::string::npos) << json;

    const auto with_fit = write("stl_fitted.toml", stl_water("stl_fitted", "reduced",
                                                             "[cargo.reduced]\nparameters = \"" + fitted.string() + "\"\n"));
    r = run_cli("run -q " + with_fit.string() + " -o " + (dir_ / "with_fit").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(read_file(dir_ / "with_fit" / "summary.json").find("\"reduced liquid\""), std::string::npos);
}

// Bad input: a key of the other kind of reduced cargo, a fitted file of a liquid for a granulate,
// a run folder that is not a prescribed-motion run; each message names what was expected.
TEST_F(ReducedCli, BadInputGetsAMessageNamingTheKey) {
    const auto wrong_key = bed("wrong_key", "[-6.0, 0.0, 0.0]", "0.2", "reduced", "[cargo.reduced]\nmodes = 2\n");
    auto r = run_cli("check " + wrong_key.string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("cargo.reduced"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("'modes', which belongs to the other kind of reduced cargo"), std::string::npos) << r.output;

    const auto liquid_file = write("liquid_fit.toml", "kind = \"liquid\"\n[compartment_1.along_1]\nfrequency_hz = 0.5\n"
                                                      "mass = 10.0\nheight = 0.0\ndamping_ratio = 0.01\n");
    const auto wrong_kind = bed("wrong_kind", "[-6.0, 0.0, 0.0]", "0.2", "reduced",
                                "[cargo.reduced]\nparameters = \"" + liquid_file.string() + "\"\n");
    r = run_cli("check " + wrong_kind.string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("\"granular\", the scenario's cargo"), std::string::npos) << r.output;

    r = run_cli("fit-reduced " + dir_.string() + " -o " + (dir_ / "x.toml").string());
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("not a finished run folder"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "x.toml"));
}

}  // namespace
}  // namespace cargodyn
