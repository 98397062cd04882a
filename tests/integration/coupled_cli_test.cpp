// Coupled runs through the cargodyn program: the truck braking with a small granular cargo writes
// every result and caches its settled state; `cargodyn serve` + transport = "tcp" reproduces the
// in-process run bit for bit; `cargodyn compare` overlays runs and tabulates them.
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include <filesystem>

namespace cargodyn {
namespace {

namespace fs = std::filesystem;
using testing_support::read_file;
using testing_support::run_cli;
using testing_support::start_server;

class CoupledCli : public testing_support::CliTest {
protected:
    /// A truck braking at load case 3 with about 450 spheres in a small box; `coupling` and
    /// `model` vary per test.
    fs::path scenario(const std::string& name, const std::string& model = "granular",
                      const std::string& coupling = "") const {
        return write(name + ".toml", R"([run]
name = ")" + name + R"("
duration = 0.6
[tank]
shape = "box"
length = 1.0
width = 0.8
height = 0.6
[cargo]
model = ")" + model + R"("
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
)" + coupling + R"(
[output]
frames_per_second = 10.0
samples_per_second = 200.0
figures = false
csv_precision = 17  # every bit: the TCP run is compared with the in-process one as text
)");
    }

    /// The run of `model` through `cargodyn serve` and transport = "tcp" against the same run in
    /// process: raw IEEE doubles over the wire and the same model on both sides give identical files.
    void expect_tcp_equals_in_process(const std::string& model) const {
        const auto in_process = dir_ / (model + "_in_process");
        ASSERT_EQ(run_cli("run -q " + scenario("coupled", model).string() + " -o " + in_process.string()).exit_code, 0);

        // the server on a free port; its first log line names it
        const auto log = dir_ / (model + "_serve.log");
        const auto served = scenario("served", model);
        const std::string port = start_server(served.string() + " --max-sessions 1", log);
        ASSERT_FALSE(port.empty());

        const auto tcp = dir_ / (model + "_tcp");
        const auto r = run_cli("run -q " + scenario("coupled", model, "transport = \"tcp\"\nport = " + port).string() +
                               " -o " + tcp.string());
        ASSERT_EQ(r.exit_code, 0) << r.output << read_file(log);
        EXPECT_EQ(read_file(tcp / "cargo_wrench.csv"), read_file(in_process / "cargo_wrench.csv"));
        EXPECT_EQ(read_file(tcp / "timeseries.csv"), read_file(in_process / "timeseries.csv"));
        EXPECT_NE(read_file(tcp / "cosim.json").find("\"transport\": \"tcp\""), std::string::npos);
    }
};

TEST_F(CoupledCli, RunWritesEveryResultAndCachesTheSettledState) {
    const auto out = dir_ / "out";
    const auto r = run_cli("run -q " + scenario("coupled").string() + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* name : {"timeseries.csv", "summary.json", "cargo_wrench.csv", "cosim.json",
                             "settle.json", "settled.ckpt", "tank.vtp", "particles.pvd"})
        EXPECT_TRUE(fs::exists(out / name)) << name;
    EXPECT_NE(read_file(out / "settle.json").find("\"from_cache\": false"), std::string::npos);
    // 0.6 s at H = 1 ms: an exchange before every vehicle step at an interval end, so 599 (the
    // last interval's wrench would act after the run), one line each plus the header
    const std::string wrench = read_file(out / "cargo_wrench.csv");
    EXPECT_EQ(std::count(wrench.begin(), wrench.end(), '\n'), 600);

    // the same cargo again, now as its rigid twin: taken from the cache, not settled again
    const auto rigid = dir_ / "rigid";
    const auto r2 = run_cli("run -q " + scenario("rigid", "rigid").string() + " -o " + rigid.string());
    ASSERT_EQ(r2.exit_code, 0) << r2.output;
    EXPECT_NE(read_file(rigid / "settle.json").find("\"from_cache\": true"), std::string::npos);
    EXPECT_NE(read_file(rigid / "cosim.json").find("\"cargo_model\": \"rigid\""), std::string::npos);
    // the rigid twin goes through the same coupler as the particles; its wrench is exactly the
    // one the coupler subtracts (the vehicle carries that body itself), so the vehicle gets zero
    std::istringstream rows(read_file(rigid / "cargo_wrench.csv"));
    std::string line;
    std::getline(rows, line);  // header
    int checked = 0;
    while (std::getline(rows, line)) {
        std::vector<double> v;
        std::istringstream fields(line);
        for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
        ASSERT_EQ(v.size(), 22u) << line;
        for (int k = 1; k <= 6; ++k) ASSERT_EQ(v[k], v[k + 6]) << "cargo and rigid differ: " << line;
        for (int k = 13; k <= 18; ++k) ASSERT_EQ(v[k], 0.0) << "applied is not zero: " << line;
        ++checked;
    }
    EXPECT_EQ(checked, 599);
}

TEST_F(CoupledCli, TcpRunEqualsTheInProcessRunBitForBit) { expect_tcp_equals_in_process("granular"); }

// the reduced cargo (docs/models/reduced_cargo.md) behind the same server, with no change to it
TEST_F(CoupledCli, TcpRunOfAReducedCargoEqualsTheInProcessRunBitForBit) { expect_tcp_equals_in_process("reduced"); }

TEST_F(CoupledCli, CompareOverlaysRunsAndTabulatesThem) {
    const auto a = dir_ / "granular", b = dir_ / "rigid";
    ASSERT_EQ(run_cli("run -q " + scenario("granular").string() + " -o " + a.string()).exit_code, 0);
    ASSERT_EQ(run_cli("run -q " + scenario("rigid", "rigid").string() + " -o " + b.string()).exit_code, 0);
    const auto out = dir_ / "compare";
    const auto r = run_cli("compare -q " + a.string() + " " + b.string() + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(out / "braking.png"));
    const std::string table = read_file(out / "summary.md");
    EXPECT_NE(table.find("| granular | granular ("), std::string::npos) << table;
    EXPECT_NE(table.find("| rigid | rigid twin"), std::string::npos) << table;

    // a folder that is not a run: a clear error and nothing written
    const auto bad = run_cli("compare " + a.string() + " " + dir_.string() + " -o " + (dir_ / "c2").string());
    EXPECT_EQ(bad.exit_code, 3) << bad.output;
    EXPECT_NE(bad.output.find("not a finished vehicle run directory"), std::string::npos) << bad.output;
    EXPECT_FALSE(fs::exists(dir_ / "c2"));
}

TEST_F(CoupledCli, BadCouplingTablesAreNamedAndAnAbsentServerIsAClearError) {
    const auto misspelt = run_cli("check " + scenario("misspelt", "granular", "exchange_intervall = 0.002").string());
    EXPECT_EQ(misspelt.exit_code, 2) << misspelt.output;
    EXPECT_NE(misspelt.output.find("exchange_intervall"), std::string::npos) << misspelt.output;

    const auto no_port = run_cli("check " + scenario("no_port", "granular", "transport = \"tcp\"").string());
    EXPECT_EQ(no_port.exit_code, 2) << no_port.output;
    EXPECT_NE(no_port.output.find("port"), std::string::npos) << no_port.output;

    // nobody listens on port 1: the run stops with a protocol error and leaves no folder behind
    const auto out = dir_ / "out";
    const auto absent = run_cli("run -q " +
                                scenario("absent", "granular", "transport = \"tcp\"\nport = 1\ntimeout = 2.0").string() +
                                " -o " + out.string());
    EXPECT_EQ(absent.exit_code, 5) << absent.output;
    EXPECT_NE(absent.output.find("127.0.0.1"), std::string::npos) << absent.output;
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace cargodyn
