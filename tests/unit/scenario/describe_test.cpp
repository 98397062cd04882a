// describe(): the `cargodyn check` summary names tank, cargo, motion and duration; the particle
// count estimate follows the filled volume.

#include "cargodyn/scenario/describe.hpp"

#include "cargodyn/scenario/load_scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cargodyn::scenario {
namespace {

const std::filesystem::path scenarios_dir =
    std::filesystem::path(CARGODYN_SOURCE_DIR) / "scenarios";

TEST(Describe, SummaryNamesTankCargoMotionAndDuration) {
    const std::string text = describe(load_scenario(scenarios_dir / "demo_braking_granular.toml"));
    EXPECT_NE(text.find("duration 2 s"), std::string::npos) << text;
    EXPECT_NE(text.find("box 1 x 0.5 x 0.5 m, 1 compartment"), std::string::npos) << text;
    EXPECT_NE(text.find("fill fraction 0.5"), std::string::npos) << text;
    EXPECT_NE(text.find("hertz_mindlin young_modulus 5e+06 Pa, poisson_ratio 0.3"), std::string::npos) << text;
    EXPECT_NE(text.find("constant_acceleration [-5, 0, 0] m/s^2"), std::string::npos) << text;
    EXPECT_NE(text.find("20 frames/s"), std::string::npos) << text;
}

TEST(Describe, RollAmplitudeIsShownInDegrees) {
    const std::string text = describe(load_scenario(scenarios_dir / "roll_sine_cylinder.toml"));
    EXPECT_NE(text.find("roll_sine amplitude 5 deg at 0.8 Hz"), std::string::npos) << text;
}

TEST(Describe, ParticleCountFollowsTheFilledBoxVolume) {
    // 0.6 packing fraction of half of a 1 x 0.5 x 0.5 m box over one sphere's volume
    constexpr double tolerance = 1e-9;  // round-off only: the estimate is a closed formula
    Scenario s;
    s.tank.shape = TankShape::box;
    s.tank.length = 1.0;
    s.tank.width = 0.5;
    s.tank.height = 0.5;
    s.cargo.fill_fraction = 0.5;
    s.cargo.granular.radius = 0.01;
    const double sphere = 4.0 / 3.0 * std::numbers::pi * 1e-6;
    EXPECT_NEAR(estimated_particle_count(s) / (0.6 * 0.125 / sphere), 1.0, tolerance);
}

TEST(Describe, HalfFullCylinderHoldsHalfItsVolume) {
    constexpr double tolerance = 1e-9;  // the circular segment at h = r is exactly half the disc
    Scenario s;
    s.tank.shape = TankShape::cylinder;
    s.tank.length = 2.0;
    s.tank.radius = 0.5;
    s.cargo.fill_fraction = 0.5;
    s.cargo.granular.radius = 0.01;
    const double sphere = 4.0 / 3.0 * std::numbers::pi * 1e-6;
    const double half_volume = 0.5 * std::numbers::pi * 0.25 * 2.0;
    EXPECT_NEAR(estimated_particle_count(s) / (0.6 * half_volume / sphere), 1.0, tolerance);
}

TEST(Describe, ParticleCountFromMassIgnoresPacking) {
    constexpr double tolerance = 1e-9;  // round-off only
    Scenario s;
    s.cargo.mass = 100.0;
    s.cargo.granular.radius = 0.01;
    s.cargo.granular.density = 2500.0;
    const double particle_mass = 2500.0 * 4.0 / 3.0 * std::numbers::pi * 1e-6;
    EXPECT_NEAR(estimated_particle_count(s) / (100.0 / particle_mass), 1.0, tolerance);
}

}  // namespace
}  // namespace cargodyn::scenario
