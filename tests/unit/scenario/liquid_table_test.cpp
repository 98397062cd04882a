// [cargo] model = "liquid" and its [cargo.liquid] table: defaults, every key read, and each kind
// of mistake reported with file, line, key and what was expected (house-style B.8).

#include "cargodyn/scenario/load_scenario.hpp"

#include "cargodyn/core/error.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <unistd.h>

namespace cargodyn::scenario {
namespace {

const std::string liquid_text = R"([run]
duration = 1.0

[tank]
shape = "box"
length = 0.4
width = 0.1
height = 0.3

[cargo]
model = "liquid"
fill_fraction = 0.5

[cargo.liquid]
spacing = 0.01
speed_of_sound = 10.0

[motion]
kind = "rest"
)";

/// Loads `text` from a temporary file; returns the ScenarioError message, or "" when it loads.
std::string load_error(const std::string& text, Scenario* out = nullptr) {
    const auto file = std::filesystem::temp_directory_path() /
                      ("cargodyn_liquid_table_" + std::to_string(::getpid()) + ".toml");
    std::ofstream(file) << text;
    std::string message;
    try {
        Scenario s = load_scenario(file);
        if (out) *out = s;
    } catch (const ScenarioError& e) {
        message = e.what();
    }
    std::filesystem::remove(file);
    return message;
}

/// liquid_text with the first `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
    std::string s = liquid_text;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}

::testing::AssertionResult mentions(const std::string& message, const std::string& part) {
    if (message.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << part << "' not in: '" << message << "'";
}

TEST(LiquidTable, MinimalTableLoadsWithTheDocumentedDefaults) {
    Scenario s;
    ASSERT_EQ(load_error(liquid_text, &s), "");
    EXPECT_EQ(s.cargo.model, CargoModelKind::liquid);
    const LiquidConfig& l = s.cargo.liquid;
    EXPECT_EQ(l.spacing, 0.01);
    EXPECT_EQ(l.speed_of_sound, 10.0);
    EXPECT_EQ(l.density, 1000.0);
    EXPECT_EQ(l.kernel, "wendland_c2");
    EXPECT_EQ(l.wall, "boundary_particles");
    EXPECT_EQ(l.smoothing_ratio, 1.5);
    EXPECT_EQ(l.courant, 0.3);
    EXPECT_EQ(l.integrator, "verlet");
}

TEST(LiquidTable, EveryKeyIsRead) {
    Scenario s;
    const std::string text = edited("speed_of_sound = 10.0\n", R"(speed_of_sound = 12.0
density = 998.0
gamma = 7.0
kernel = "cubic_spline"
smoothing_ratio = 1.3
artificial_viscosity = 0.05
density_diffusion = 0.2
kinematic_viscosity = 1e-6
courant = 0.25
integrator = "predictor_corrector"
wall = "penalty"
wall_stiffness_factor = 2.0
wall_damping_ratio = 0.3
)");
    ASSERT_EQ(load_error(text, &s), "");
    const LiquidConfig& l = s.cargo.liquid;
    EXPECT_EQ(l.density, 998.0);
    EXPECT_EQ(l.kernel, "cubic_spline");
    EXPECT_EQ(l.smoothing_ratio, 1.3);
    EXPECT_EQ(l.artificial_viscosity, 0.05);
    EXPECT_EQ(l.density_diffusion, 0.2);
    EXPECT_EQ(l.kinematic_viscosity, 1e-6);
    EXPECT_EQ(l.courant, 0.25);
    EXPECT_EQ(l.integrator, "predictor_corrector");
    EXPECT_EQ(l.wall, "penalty");
    const auto& penalty = std::get<sph::PenaltyWall::Parameters>(l.wall_parameters);
    EXPECT_EQ(penalty.wall_stiffness_factor, 2.0);
    EXPECT_EQ(penalty.wall_damping_ratio, 0.3);
}

TEST(LiquidTable, MistakesNameFileLineKeyAndExpectation) {
    // unknown kernel: the valid keywords are listed
    auto e = load_error(edited("speed_of_sound = 10.0\n", "speed_of_sound = 10.0\nkernel = \"gauss\"\n"));
    EXPECT_TRUE(mentions(e, ":17: key 'cargo.liquid.kernel'"));
    EXPECT_TRUE(mentions(e, "\"wendland_c2\", \"cubic_spline\""));
    e = load_error(edited("speed_of_sound = 10.0\n", "speed_of_sound = 10.0\nintegrator = \"euler\"\n"));
    EXPECT_TRUE(mentions(e, "'cargo.liquid.integrator'"));
    EXPECT_TRUE(mentions(e, "\"verlet\", \"predictor_corrector\""));
    // a penalty key with boundary particles
    e = load_error(edited("speed_of_sound = 10.0\n", "speed_of_sound = 10.0\nwall_damping_ratio = 0.1\n"));
    EXPECT_TRUE(mentions(e, "'cargo.liquid.wall_damping_ratio'"));
    EXPECT_TRUE(mentions(e, "belongs to wall = \"penalty\""));
    // out of range, with the unit
    e = load_error(edited("speed_of_sound = 10.0", "speed_of_sound = -1.0"));
    EXPECT_TRUE(mentions(e, ":16: key 'cargo.liquid.speed_of_sound': expected a number > 0 [m/s]"));
    // spacing too coarse for the tank
    e = load_error(edited("spacing = 0.01", "spacing = 0.05"));
    EXPECT_TRUE(mentions(e, "'cargo.liquid.spacing'"));
    EXPECT_TRUE(mentions(e, "four particles across"));
    // misspelt key
    e = load_error(edited("spacing = 0.01", "spacing = 0.01\nspaceing = 0.02"));
    EXPECT_TRUE(mentions(e, "did you mean 'spacing'"));
    // a granular key or table with the liquid model
    e = load_error(edited("fill_fraction = 0.5", "fill_fraction = 0.5\njitter = 0.1"));
    EXPECT_TRUE(mentions(e, "'cargo.jitter'"));
    EXPECT_TRUE(mentions(e, "model = \"granular\""));
    // the table is required
    e = load_error(edited("[cargo.liquid]\nspacing = 0.01\nspeed_of_sound = 10.0\n", ""));
    EXPECT_TRUE(mentions(e, "missing table [cargo.liquid]"));
    // speed of sound is required
    e = load_error(edited("speed_of_sound = 10.0\n", ""));
    EXPECT_TRUE(mentions(e, "'cargo.liquid.speed_of_sound'"));
}

}  // namespace
}  // namespace cargodyn::scenario

namespace cargodyn::scenario {
namespace {

// model = "rigid" takes the rigid twin of the particle cargo its table describes.
TEST(LiquidTable, RigidCargoSettlesAsTheParticleModelOfItsTable) {
    Scenario s;
    ASSERT_EQ(load_error(edited("model = \"liquid\"", "model = \"rigid\""), &s), "");
    EXPECT_EQ(s.cargo.model, CargoModelKind::rigid);
    EXPECT_EQ(s.cargo.settles_as, CargoModelKind::liquid);
    EXPECT_DOUBLE_EQ(s.cargo.liquid.spacing, 0.01);

    ASSERT_EQ(load_error(liquid_text, &s), "");
    EXPECT_EQ(s.cargo.settles_as, CargoModelKind::liquid);

    const std::string both = load_error(
        edited("model = \"liquid\"", "model = \"rigid\"") +
        "\n[cargo.granular]\nradius = 0.005\ndensity = 2500.0\nlaw = \"hertz_mindlin\"\nyoung_modulus = 5e6\n");
    EXPECT_NE(both.find("cargo.liquid"), std::string::npos) << both;
    EXPECT_NE(both.find("one of [cargo.granular] and [cargo.liquid]"), std::string::npos) << both;
}

}  // namespace
}  // namespace cargodyn::scenario
