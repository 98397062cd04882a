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

    const auto reduced = bed("reduced", "[-6.0, 0.0, 0.0]", "0.2", "reduced",
                             "[cargo.reduced]\nparameters = \"" + fitted.string() + "\"\n");
    const auto r = run_cli("run -q " + reduced.string() + " -o " + (dir_ / "reduced_run").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string summary = read_file(dir_ / "reduced_run" / "summary.json");
    EXPECT_NE(summary.find("\"reduced\""), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"flowing_fraction\""), std::string::npos) << summary;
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
