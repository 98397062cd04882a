// The settled-state cache hands back a state only when everything that made it is the same: for
// each input the settled state depends on, a change gives "from_cache": false; for an input it
// does not depend on (the run's duration, its motion, the output rates), "from_cache": true.
// The bug this guards: the key once left out the tank's reference point (the mesh is shifted by
// it) and keyed an STL tank by its path, not its contents.
#include "cargodyn/geometry/stl.hpp"
#include "cargodyn/geometry/tank_builders.hpp"
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace cargodyn {
namespace {

namespace fs = std::filesystem;

using testing_support::read_file;
using testing_support::run_cli;

class SettledCache : public testing_support::CliTest {
protected:
    /// A tiny scenario (about 100 spheres, 0.15 s of settling); `[tank]` is given separately.
    std::string scenario(const std::string& tank, const std::string& from = "", const std::string& to = "") const {
        std::string s = "[run]\nname = \"cache\"\nduration = 0.05\n" + tank + R"(
[cargo]
model = "granular"
fill_fraction = 0.4
jitter = 0.02
[cargo.granular]
radius = 0.005
density = 2500.0
law = "hertz_mindlin"
young_modulus = 5e6
friction = 0.5
[settling]
max_time = 0.15
min_time = 0.05
[motion]
kind = "constant_acceleration"
acceleration = [-3.0, 0.0, 0.0]
[output]
frames_per_second = 40.0
samples_per_second = 500.0
)";
        if (!from.empty()) {
            const auto at = s.find(from);
            EXPECT_NE(at, std::string::npos) << from;
            if (at != std::string::npos) s.replace(at, from.size(), to);
        }
        return s;
    }
    static std::string box_tank() {
        return "[tank]\nshape = \"box\"\nlength = 0.1\nwidth = 0.06\nheight = 0.06\n";
    }
    /// Settle `text` into a fresh folder; whether the state came from the cache.
    bool settled_from_cache(const std::string& text) {
        const auto file = write("cache.toml", text);
        const auto out = dir_ / ("settled_" + std::to_string(++runs_));
        const auto r = run_cli("settle -q -j 1 " + file.string() + " -o " + out.string());
        EXPECT_EQ(r.exit_code, 0) << r.output;
        const std::string json = read_file(out / "settle.json");
        const bool hit = json.find("\"from_cache\": true") != std::string::npos;
        EXPECT_TRUE(hit || json.find("\"from_cache\": false") != std::string::npos) << json;
        return hit;
    }
    int runs_ = 0;
};

TEST_F(SettledCache, EveryKeyedInputMissesAndEveryOtherHits) {
    const std::string base = scenario(box_tank());
    ASSERT_FALSE(settled_from_cache(base));
    ASSERT_TRUE(settled_from_cache(base));

    struct Change {
        const char* what;
        std::string text;
    };
    const Change keyed[] = {
        {"reference point", scenario(box_tank() + "reference_point = [0.01, 0.0, 0.0]\n")},
        {"tank length", scenario(box_tank(), "length = 0.1", "length = 0.11")},
        {"fill fraction", scenario(box_tank(), "fill_fraction = 0.4", "fill_fraction = 0.35")},
        {"jitter", scenario(box_tank(), "jitter = 0.02", "jitter = 0.03")},
        {"seed", scenario(box_tank(), "duration = 0.05", "duration = 0.05\nseed = 7")},
        {"radius", scenario(box_tank(), "radius = 0.005", "radius = 0.0055")},
        {"friction", scenario(box_tank(), "friction = 0.5", "friction = 0.4")},
        {"skin", scenario(box_tank(), "friction = 0.5", "friction = 0.5\nskin = 0.001")},
        {"settling time", scenario(box_tank(), "max_time = 0.15", "max_time = 0.2")},
    };
    for (const auto& c : keyed) EXPECT_FALSE(settled_from_cache(c.text)) << c.what << " is not in the key";

    const Change unkeyed[] = {
        {"duration", scenario(box_tank(), "duration = 0.05", "duration = 0.5")},
        {"motion", scenario(box_tank(), "[-3.0, 0.0, 0.0]", "[2.0, 1.0, 0.0]")},
        {"frame rate", scenario(box_tank(), "frames_per_second = 40.0", "frames_per_second = 5.0")},
        {"sample rate", scenario(box_tank(), "samples_per_second = 500.0", "samples_per_second = 100.0")},
    };
    for (const auto& c : unkeyed) EXPECT_TRUE(settled_from_cache(c.text)) << c.what << " is in the key";
}

TEST_F(SettledCache, CheckReportsThePackingOfTheCachedState) {
    const auto file = write("cache.toml", scenario(box_tank()));
    auto r = run_cli("check " + file.string());
    EXPECT_NE(r.output.find("packing   not settled yet"), std::string::npos) << r.output;
    ASSERT_FALSE(settled_from_cache(scenario(box_tank())));
    // this bed is four spheres deep: settled, but with no interior two diameters from its bounds
    r = run_cli("check " + file.string());
    EXPECT_NE(r.output.find("packing   settled ("), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("too thin a bed"), std::string::npos) << r.output;
    EXPECT_NE(read_file(dir_ / ("settled_" + std::to_string(runs_)) / "settle.json").find("\"solid_fraction\": null"),
              std::string::npos);
}

TEST_F(SettledCache, AnStlTankIsKeyedByItsContentsNotItsPath) {
    const auto stl = dir_ / "tank.stl";
    geometry::write_stl(stl, geometry::make_box_tank(0.1, 0.06, 0.06, 1, 0.0), geometry::StlFormat::ascii);
    const std::string tank = "[tank]\nshape = \"stl\"\nmesh = \"" + stl.string() + "\"\n";
    ASSERT_FALSE(settled_from_cache(scenario(tank)));
    ASSERT_TRUE(settled_from_cache(scenario(tank)));
    // the same file name, other contents: a longer box
    geometry::write_stl(stl, geometry::make_box_tank(0.12, 0.06, 0.06, 1, 0.0), geometry::StlFormat::ascii);
    EXPECT_FALSE(settled_from_cache(scenario(tank)));
    // other contents again, then back: the first state is found again under the first contents
    geometry::write_stl(stl, geometry::make_box_tank(0.1, 0.06, 0.06, 1, 0.0), geometry::StlFormat::ascii);
    EXPECT_TRUE(settled_from_cache(scenario(tank)));
    // the same contents at another path: the same state
    const auto copy = dir_ / "copy.stl";
    fs::copy_file(stl, copy);
    EXPECT_TRUE(settled_from_cache(scenario("[tank]\nshape = \"stl\"\nmesh = \"" + copy.string() + "\"\n")));
    // the reference point moves the mesh in the tank frame
    EXPECT_FALSE(settled_from_cache(scenario(tank + "reference_point = [0.0, 0.0, 0.005]\n")));
}

}  // namespace
}  // namespace cargodyn
