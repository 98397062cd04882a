// A shipped vehicle scenario starts from the equilibrium of the loaded truck: from t = 0 until
// the manoeuvre begins (the samples before 0.5 s, the brake onset; the lane changes steer later
// still) every wheel's normal force is its static value, *_fz_norm = 1.000 +- 0.002 (the
// tolerance the redesign issue asks for). Reference: the normal forces at the end of the steady
// straight run that precedes t = 0 (vehicle::Manoeuvre). Measured: 2e-5 for the truck alone and
// the rigid twin, 1e-3 with the granulate (its own small surge as the run starts). Without the
// steady run the lever-rule start position swung the forces by 0.4 % in the first 0.3 s, and a
// cargo whose settled centre of gravity was off the centre plane rolled the truck by 3.4 % (the
// demo's, from a fill that ended on one side of its last layer).
// The truck-alone scenarios and the demo (granular and its rigid twin) run here in full; the
// paper's 7,600-sphere and liquid scenarios are checked by `make paper`
// (tools/check_equilibrium_start.py, the same check; docs/results.md).
#include "support/cli_runner.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace cargodyn {
namespace {

namespace fs = std::filesystem;
using testing_support::read_file;
using testing_support::run_cli;

class EquilibriumStart : public testing_support::CliTest,
                         public ::testing::WithParamInterface<const char*> {};

TEST_P(EquilibriumStart, EveryWheelCarriesItsStaticLoadBeforeTheManoeuvre) {
    const fs::path scenario = fs::path(CARGODYN_SOURCE_DIR) / "scenarios" / (std::string(GetParam()) + ".toml");
    const auto out = dir_ / "out";
    const auto r = run_cli("run -q -j 1 " + scenario.string() + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;

    std::istringstream csv(read_file(out / "timeseries.csv"));
    std::string line;
    std::getline(csv, line);
    std::vector<std::string> names;
    std::istringstream header(line);
    for (std::string name; std::getline(header, name, ',');) names.push_back(name);
    std::vector<std::size_t> fz_norm;
    for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k].find("_fz_norm") != std::string::npos) fz_norm.push_back(k);
    ASSERT_EQ(fz_norm.size(), 4u) << line;

    int rows = 0;
    double largest = 0.0;  // |F_z / F_z,static - 1|
    while (std::getline(csv, line)) {
        std::vector<double> v;
        std::istringstream fields(line);
        for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
        if (v[0] >= 0.5) break;
        for (std::size_t k : fz_norm) {
            EXPECT_NEAR(v[k], 1.0, 0.002) << names[k] << " at t = " << v[0] << " s";
            largest = std::max(largest, std::abs(v[k] - 1.0));
        }
        ++rows;
    }
    EXPECT_GT(rows, 0);
    test::record_measuredf("%s %.1g", GetParam(), largest);
}

INSTANTIATE_TEST_SUITE_P(Shipped, EquilibriumStart,
                         ::testing::Values("vehicle_braking_lc1_rigid", "vehicle_braking_lc2_rigid",
                                           "vehicle_braking_lc3_rigid", "vehicle_lane_change_15_rigid",
                                           "vehicle_lane_change_17_5_rigid", "demo_braking_lc3",
                                           "demo_braking_lc3_rigid"));

}  // namespace
}  // namespace cargodyn
