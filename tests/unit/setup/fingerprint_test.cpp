// The settled-state key (setup::fingerprint) of the poured fill: a stated solid fraction is part
// of the key, each value its own, and a lattice fill's key is the one it had before pouring
// existed (so the states cached then are still found). The keyed inputs of the lattice fill are
// held by tests/integration/settled_cache_test.cpp through the program.
#include "cargodyn/core/error.hpp"
#include "cargodyn/scenario/load_scenario.hpp"
#include "cargodyn/setup/cargo_setup.hpp"

#include <gtest/gtest.h>
#include <fstream>
#include <string>

namespace cargodyn {
namespace {

scenario::Scenario scenario_with(const std::string& extra) {
    const std::string text = R"([run]
name = "key"
duration = 0.1
[tank]
shape = "box"
length = 0.5
width = 0.5
height = 0.6
[cargo]
model = "granular"
fill_fraction = 0.6
)" + extra + R"(
[cargo.granular]
radius = 0.02
density = 2500.0
law = "hertz_mindlin"
young_modulus = 5e6
[motion]
kind = "rest"
)";
    // a file per test: ctest runs the tests of this program side by side
    const std::string file = testing::TempDir() + "/cargodyn_key_" +
                             testing::UnitTest::GetInstance()->current_test_info()->name() +
                             ".toml";
    std::ofstream(file) << text;
    return scenario::load_scenario(file);
}

TEST(SettledKey, TheStatedSolidFractionIsKeyed) {
    const std::string lattice = setup::fingerprint(scenario_with(""));
    const std::string loose = setup::fingerprint(scenario_with("solid_fraction = 0.6"));
    const std::string dense = setup::fingerprint(scenario_with("solid_fraction = 0.62"));
    EXPECT_NE(lattice, loose);
    EXPECT_NE(loose, dense);
    EXPECT_EQ(loose, setup::fingerprint(scenario_with("solid_fraction = 0.6")));
    // the lattice fill's words, as they were: nothing between the seed and the granular model
    EXPECT_NE(lattice.find("seed=1; granular"), std::string::npos) << lattice;
    EXPECT_NE(loose.find("seed=1 poured=0.6; granular"), std::string::npos) << loose;
}

TEST(SettledKey, ASolidFractionOutOfRangeIsRefusedByTheLoader) {
    try {
        (void)scenario_with("solid_fraction = 0.8");
        FAIL() << "expected ScenarioError";
    } catch (const ScenarioError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("cargo.solid_fraction"), std::string::npos) << m;
        EXPECT_NE(m.find("0.7"), std::string::npos) << m;
    }
}

}  // namespace
}  // namespace cargodyn
