// A coupled run with a liquid cargo through `cargodyn serve` + transport = "tcp" gives the
// in-process run bit for bit: the truck brakes at load case 3 with 360 SPH particles of water in a
// small box tank.
// Reference: the same scenario run in one process (`cargodyn run`, transport "in_process").
// Tolerance: none, the result files must be byte-identical. The protocol carries doubles as their
// IEEE bits (docs/cosim-protocol.md) and both sides run the same cargo::LiquidCargoModel on one thread
// from the same settled state: the in-process run settles it, the server takes it from the cache
// (the path that once differed: a freshly settled liquid kept its settling neighbour lists).
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace cargodyn {
namespace {

namespace fs = std::filesystem;
using testing_support::read_file;
using testing_support::run_cli;
using testing_support::start_server;

class LiquidCoupledCli : public testing_support::CliTest {
protected:
    /// A truck braking from 40 km/h at load case 3, from t = 0.1 s, with water filling 40 % of a
    /// 0.6 x 0.32 x 0.3 m box: 15 x 8 x 3 = 360 particles at 4 cm spacing (23 kg); `coupling`
    /// adds keys to [coupling].
    fs::path scenario(const std::string& name, const std::string& coupling = "") const {
        return write(name + ".toml", R"([run]
name = ")" + name + R"("
duration = 0.6
[tank]
shape = "box"
length = 0.6
width = 0.32
height = 0.3
[cargo]
model = "liquid"
fill_fraction = 0.4
[cargo.liquid]
spacing = 0.04
speed_of_sound = 10.0
[settling]
max_time = 0.3
min_time = 0.1
[vehicle]
file = ")" + std::string(CARGODYN_SOURCE_DIR) + R"(/models/truck_18t.toml"
[manoeuvre]
kind = "braking"
entry_speed_kmh = 40.0
load_case = 3
brake_start_time = 0.1
[coupling]
exchange_interval = 0.001
)" + coupling + R"(
[output]
frames_per_second = 10.0
samples_per_second = 200.0
figures = false
csv_precision = 17  # every bit: the TCP run is compared with the in-process one as text
)");
    }
};

/// The largest |value| in column `column` (0 = time) of a CSV file with one header line.
double largest_magnitude(const std::string& csv, std::size_t column) {
    std::istringstream lines(csv);
    std::string line;
    std::getline(lines, line);
    double largest = 0.0;
    while (std::getline(lines, line)) {
        std::istringstream cells(line);
        std::string cell;
        for (std::size_t k = 0; k <= column && std::getline(cells, cell, ','); ++k)
            if (k == column) largest = std::max(largest, std::abs(std::stod(cell)));
    }
    return largest;
}

TEST_F(LiquidCoupledCli, TcpRunEqualsTheInProcessRunBitForBit) {
    // in process first: it settles the water and caches the settled state
    const auto in_process = dir_ / "in_process";
    const auto r0 =
        run_cli("run -q -j 1 " + scenario("coupled").string() + " -o " + in_process.string());
    ASSERT_EQ(r0.exit_code, 0) << r0.output;
    EXPECT_NE(read_file(in_process / "settle.json").find("\"from_cache\": false"),
              std::string::npos);

    // the server on a free port, from the cached state; its first log line names the port
    const auto log = dir_ / "serve.log";
    const auto served = scenario("served");
    const std::string port = start_server("-j 1 " + served.string() + " --max-sessions 1", log);
    ASSERT_FALSE(port.empty());

    const auto tcp = dir_ / "tcp";
    const auto tcp_scenario = scenario("coupled", "transport = \"tcp\"\nport = " + port);
    const auto r = run_cli("run -q -j 1 " + tcp_scenario.string() + " -o " + tcp.string());
    ASSERT_EQ(r.exit_code, 0) << r.output << read_file(log);
    EXPECT_NE(read_file(tcp / "cosim.json").find("\"transport\": \"tcp\""), std::string::npos);
    EXPECT_NE(read_file(tcp / "cosim.json").find("\"cargo_model\": \"liquid\""), std::string::npos);

    const std::string wrench = read_file(in_process / "cargo_wrench.csv");
    EXPECT_EQ(std::count(wrench.begin(), wrench.end(), '\n'), 600);  // 599 exchanges + header
    EXPECT_EQ(read_file(tcp / "cargo_wrench.csv"), wrench);
    EXPECT_EQ(read_file(tcp / "timeseries.csv"), read_file(in_process / "timeseries.csv"));

    // the series compared are not those of water at rest: the surge loads the front wall with
    // more than half the water's weight (column 1: cargo_force_world_x)
    constexpr double water_weight = 23.17 * 9.81;  // [N], cosim.json: cargo_mass_kg
    EXPECT_GT(largest_magnitude(wrench, 1), 0.5 * water_weight);
}

}  // namespace
}  // namespace cargodyn
