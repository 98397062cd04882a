// The cargodyn program end to end: a small run produces every result file; bad scenarios stop
// with a clear message, their exit code, and no result folder (nor a temporary one) left behind.
#include "cargodyn/geometry/stl.hpp"
#include "cargodyn/geometry/tank_builders.hpp"
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace cargodyn {
namespace {

namespace fs = std::filesystem;

using testing_support::run_cli;
using Result = testing_support::CliResult;

class Cli : public testing_support::CliTest {
protected:
    /// A tiny valid scenario; `replace` edits one line of it.
    std::string scenario(const std::string& from = "", const std::string& to = "") const {
        std::string s = R"([run]
name = "tiny"
duration = 0.05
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
[settling]
max_time = 0.3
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
            s.replace(at, from.size(), to);
        }
        return s;
    }
    /// No result folder and no temporary sibling of it.
    void expect_nothing_left(const fs::path& out) const {
        EXPECT_FALSE(fs::exists(out)) << out;
        for (const auto& e : fs::directory_iterator(dir_))
            EXPECT_EQ(e.path().filename().string().find("out"), std::string::npos) << e.path();
    }
};

TEST_F(Cli, RunWritesEveryResult) {
    const auto file = write("tiny.toml", scenario());
    const auto out = dir_ / "out";
    const Result r = run_cli("run -q " + file.string() + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* name : {"timeseries.csv", "summary.json", "settle.json", "settled.ckpt",
                             "final.ckpt", "tank.vtp", "particles.pvd",
                             "particles/frame_00000.vtp", "figures/cargo_force.png"})
        EXPECT_TRUE(fs::exists(out / name)) << name;
    std::ifstream csv(out / "timeseries.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_NE(header.find("force_world_x [N]"), std::string::npos) << header;
    // the stage shares are those of the step that ran: the fused step's loops (and the staged
    // force stages of the one evaluation that primes it), never the stages it does not run
    const std::string summary_text = testing_support::read_file(out / "summary.json");
    EXPECT_NE(summary_text.find("\"per_particle_pass\""), std::string::npos) << summary_text;
    EXPECT_EQ(summary_text.find("\"integrate_second_half\""), std::string::npos) << summary_text;
    EXPECT_EQ(summary_text.find("\"check\""), std::string::npos) << summary_text;
    EXPECT_NE(header.find("time [s]"), std::string::npos);

    // a second run from the settled checkpoint does not settle again
    const auto again = write("again.toml", scenario("fill_fraction = 0.4", "fill_fraction = 0.4\ncheckpoint = \"out/settled.ckpt\""));
    const Result r2 = run_cli("run -q " + again.string() + " -o " + (dir_ / "out2").string());
    ASSERT_EQ(r2.exit_code, 0) << r2.output;
    std::ifstream summary(dir_ / "out2" / "summary.json");
    std::stringstream text;
    text << summary.rdbuf();
    EXPECT_NE(text.str().find("\"from_checkpoint\": true"), std::string::npos) << text.str();
}

// A liquid cargo through the same commands: settle, run under a prescribed motion, every result
// including the free-surface meshes (OpenVDB), and a second run from the settled-state cache.
TEST_F(Cli, LiquidRunWritesEveryResult) {
    const auto file = write("liquid.toml", R"([run]
name = "tiny_liquid"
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
kind = "constant_acceleration"
acceleration = [-2.0, 0.0, 0.0]
[output]
frames_per_second = 40.0
samples_per_second = 500.0
figures = false
)");
    const auto out = dir_ / "out";
    const Result r = run_cli("run -q " + file.string() + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* name : {"timeseries.csv", "summary.json", "settle.json", "tank.vtp", "particles.pvd",
                             "particles/frame_00000.vtp", "surface.pvd", "surface/surface_00000.vtp"})
        EXPECT_TRUE(fs::exists(out / name)) << name;
    const Result again = run_cli("run -q " + file.string() + " -o " + (dir_ / "again").string());
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_NE(testing_support::read_file(dir_ / "again" / "settle.json").find("\"from_cache\": true"),
              std::string::npos);
}

// provenance: the program names its version and commit, and every result records them
TEST_F(Cli, VersionNamesTheCommitAndEveryResultRecordsIt) {
    const Result v = run_cli("--version");
    EXPECT_EQ(v.exit_code, 0) << v.output;
    const auto at = v.output.find("(commit ");
    ASSERT_NE(at, std::string::npos) << v.output;
    const std::string commit = v.output.substr(at + 8, v.output.find(')', at) - at - 8);
    EXPECT_FALSE(commit.empty());
    const auto file = write("tiny.toml", scenario());
    const auto out = dir_ / "out";
    ASSERT_EQ(run_cli("run -q -j 1 " + file.string() + " -o " + out.string()).exit_code, 0);
    const std::string summary = testing_support::read_file(out / "summary.json");
    EXPECT_NE(summary.find("\"commit\": \"" + commit + "\""), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"threads\": 1"), std::string::npos) << summary;
}

TEST_F(Cli, CheckValidatesWithoutRunning) {
    const auto file = write("tiny.toml", scenario());
    const Result r = run_cli("check " + file.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("ok"), std::string::npos);
}

// README: a run that blows up keeps its folder as <name>.failed with error.txt, exits non-zero
// and leaves no <name>. Here it settles, then a push of 2000 m/s^2 drives the spheres through
// the wall within a few steps (the overlap bound stops it, docs/models/dem.md)
TEST_F(Cli, ARunThatBlowsUpKeepsItsFolderAsFailed) {
    const auto file = write("blow.toml", scenario("acceleration = [-3.0, 0.0, 0.0]", "acceleration = [-2000.0, 0.0, 0.0]"));
    const auto out = dir_ / "out";
    const Result r = run_cli("run -q -j 1 " + file.string() + " -o " + out.string());
    EXPECT_EQ(r.exit_code, 4) << r.output;
    EXPECT_FALSE(fs::exists(out));
    const fs::path failed = out.string() + ".failed";
    EXPECT_TRUE(fs::exists(failed / "error.txt")) << r.output;
    EXPECT_TRUE(fs::exists(failed / "settled.ckpt"));
    EXPECT_NE(testing_support::read_file(failed / "error.txt").find("overlap"), std::string::npos)
        << testing_support::read_file(failed / "error.txt");
    EXPECT_NE(r.output.find(failed.string()), std::string::npos) << "names the kept folder: " << r.output;
}

// A run killed outright (SIGKILL) leaves only its temporary folder, never <name>; the next run
// with the same -o removes that folder (its process is gone) and writes <name>
TEST_F(Cli, AKilledRunLeavesNoResultAndTheNextRunClearsItsTemporaryFolder) {
    const auto file = write("long.toml", scenario("duration = 0.05", "duration = 50.0"));
    const auto out = dir_ / "out";
    const std::string command = std::string(CARGODYN_BINARY) + " run -q -j 1 " + file.string() + " -o " +
                                out.string() + " > /dev/null 2>&1 & echo $!";
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    long pid = 0;
    ASSERT_EQ(std::fscanf(pipe, "%ld", &pid), 1);
    pclose(pipe);
    const fs::path temporary = out.string() + ".tmp-" + std::to_string(pid);
    // wait until it is running (its temporary folder holds the settled state)
    for (int k = 0; k < 600 && !fs::exists(temporary / "settle.json"); ++k) usleep(50000);
    ASSERT_TRUE(fs::exists(temporary / "settle.json"));
    ::kill(static_cast<pid_t>(pid), SIGKILL);
    for (int k = 0; k < 100 && ::kill(static_cast<pid_t>(pid), 0) == 0; ++k) usleep(20000);
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(fs::exists(temporary));

    const auto again = write("short.toml", scenario());
    const Result r = run_cli("run -q -j 1 " + again.string() + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(out / "summary.json"));
    EXPECT_FALSE(fs::exists(temporary)) << "the killed run's temporary folder is still there";
}

// check reads the files a scenario names, as the run will: a scenario that passes check does not
// fail on its input later
TEST_F(Cli, CheckReadsTheMotionTable) {
    write("table.csv", "time,x,y,z,roll,pitch,yaw\n0,0,0,0,0,0,0\n0.2,0.01,0,0,0,0,0\n0.1,0.02,0,0,0,0,0\n");
    const auto file = write("table.toml", scenario("kind = \"constant_acceleration\"\nacceleration = [-3.0, 0.0, 0.0]",
                                                   "kind = \"table\"\ntable = \"table.csv\""));
    const Result r = run_cli("check " + file.string());
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("table.csv:4: time 0.1 s is not after the previous row's 0.2 s"), std::string::npos)
        << r.output;
}

TEST_F(Cli, CheckRefusesACheckpointThatIsNotOne) {
    write("not.ckpt", "this is not a checkpoint\n");
    const auto file = write("ckpt.toml", scenario("fill_fraction = 0.4", "fill_fraction = 0.4\ncheckpoint = \"not.ckpt\""));
    const Result r = run_cli("check " + file.string());
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("not.ckpt"), std::string::npos) << r.output;
}

TEST_F(Cli, CheckNamesWhatACheckpointOfAnotherCargoWasSettledFrom) {
    const auto first = write("first.toml", scenario());
    ASSERT_EQ(run_cli("settle -q " + first.string() + " -o " + (dir_ / "settled").string()).exit_code, 0);
    // the same cargo: no warning; another friction: a warning naming it, and the run still goes
    const auto same = write("same.toml", scenario("fill_fraction = 0.4", "fill_fraction = 0.4\ncheckpoint = \"settled/settled.ckpt\""));
    const Result ok = run_cli("check " + same.string());
    EXPECT_EQ(ok.exit_code, 0) << ok.output;
    EXPECT_EQ(ok.output.find("warning"), std::string::npos) << ok.output;
    std::string other_text = scenario("fill_fraction = 0.4", "fill_fraction = 0.4\ncheckpoint = \"settled/settled.ckpt\"");
    other_text.replace(other_text.find("young_modulus = 5e6"), 19, "young_modulus = 5e6\nfriction = 0.3");
    const Result warned = run_cli("check " + write("other.toml", other_text).string());
    EXPECT_EQ(warned.exit_code, 0) << warned.output;
    EXPECT_NE(warned.output.find("warning: [cargo] checkpoint"), std::string::npos) << warned.output;
    EXPECT_NE(warned.output.find("mu=0.5 in the checkpoint, mu=0.3 here"), std::string::npos) << warned.output;
}

struct BadCase {
    const char* name;
    const char* from;
    const char* to;
    int exit_code;
    const char* message;  // must appear in the error
};

class BadScenario : public Cli, public ::testing::WithParamInterface<BadCase> {};

TEST_P(BadScenario, StopsWithItsErrorAndLeavesNothing) {
    const BadCase c = GetParam();
    const auto file = write("bad.toml", scenario(c.from, c.to));
    const auto out = dir_ / "out";
    const Result r = run_cli("run -q " + file.string() + " -o " + out.string());
    EXPECT_EQ(r.exit_code, c.exit_code) << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("bad.toml"), std::string::npos) << "names the file: " << r.output;
    expect_nothing_left(out);
}

INSTANTIATE_TEST_SUITE_P(
    Cli, BadScenario,
    ::testing::Values(
        BadCase{"unknown_key", "radius = 0.005", "radus = 0.005", 2, "radus"},
        BadCase{"wrong_type", "radius = 0.005", "radius = \"big\"", 2, "cargo.granular.radius"},
        BadCase{"negative_radius", "radius = 0.005", "radius = -0.005", 2, "cargo.granular.radius"},
        BadCase{"missing_mesh", "shape = \"box\"\nlength = 0.1\nwidth = 0.06\nheight = 0.06",
                "shape = \"stl\"\nmesh = \"no_such_tank.stl\"", 2, "no_such_tank.stl"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST_F(Cli, NonClosedStlIsRejected) {
    auto mesh = geometry::make_box_tank(0.1, 0.06, 0.06, 1, 0.0);
    mesh.triangles.pop_back();
    mesh.region.pop_back();
    geometry::write_stl(dir_ / "open.stl", mesh, geometry::StlFormat::binary);
    const auto file = write("bad.toml", scenario("shape = \"box\"\nlength = 0.1\nwidth = 0.06\nheight = 0.06",
                                                 "shape = \"stl\"\nmesh = \"open.stl\""));
    const auto out = dir_ / "out";
    const Result r = run_cli("run -q " + file.string() + " -o " + out.string());
    EXPECT_EQ(r.exit_code, 6) << r.output;
    EXPECT_NE(r.output.find("open.stl"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("not closed"), std::string::npos) << r.output;
    expect_nothing_left(out);
}

TEST_F(Cli, ExistingResultFolderIsNotOverwritten) {
    const auto file = write("tiny.toml", scenario());
    fs::create_directories(dir_ / "out");
    const Result r = run_cli("run -q " + file.string() + " -o " + (dir_ / "out").string());
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("exists"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace cargodyn
