// The cargo FMU through our own FMI importer (fmi::FmuInstance), for FMI 3.0 and 2.0: a truck run
// through the FMU equals the in-process run bit for bit; driving the FMU with a braking run's tank
// motion gives that run's cargo wrench bit for bit; save, step, restore, step again repeats the
// outputs; misuse gets an error and a message, never a crash; two instances are independent.
#include "fmu_fixture.hpp"

#include "cargodyn/cargo/rigid_cargo_model.hpp"
#include "cargodyn/core/error.hpp"
#include "cargodyn/cosim/coupler.hpp"
#include "cargodyn/cosim/recording_cargo.hpp"
#include "cargodyn/fmi/archive.hpp"
#include "cargodyn/fmu/variables.hpp"
#include "cargodyn/scenario/load_scenario.hpp"
#include "cargodyn/setup/cargo_setup.hpp"
#include "cargodyn/vehicle/manoeuvre.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

namespace cargodyn {
namespace {

namespace fs = std::filesystem;
using fmi::FmuInstance;
using fmi::Status;
using testing_support::FmuTest;
using testing_support::read_file;
using testing_support::run_cli;
using testing_support::same_bits;

/// A tank at rest, then braking at 6 m/s^2 from 10 m/s: the inputs at the start of step k (the
/// FMU holds the acceleration over the step).
TankMotion braking_motion(int k, double h) {
    TankMotion m;
    const double t = k * h, a = t < 0.01 ? 0.0 : -6.0;
    m.acceleration = Vec3(a, 0.0, 0.0);
    m.velocity = Vec3(10.0 + (t < 0.01 ? 0.0 : a * (t - 0.01)), 0.0, 0.0);
    m.position = Vec3(10.0 * t, 0.0, 1.5);
    return m;
}

/// Initialise `f` (threads 1, the given input convention) with the motion `start`.
void initialise(FmuInstance& f, const TankMotion& start, bool inputs_at_step_end = false) {
    const std::uint32_t at_end = f.value_reference("inputs_at_step_end");
    f.check(f.set_bool({&at_end, 1}, {&inputs_at_step_end, 1}), "inputs_at_step_end");
    f.check(f.enter_initialization(0.0), "enter initialization");
    f.check(f.set_real(testing_support::input_references(f), testing_support::inputs_of(start)), "inputs");
    f.check(f.exit_initialization(), "exit initialization");
}

/// One step of the braking motion: inputs, doStep, all the outputs.
std::vector<double> braking_step(FmuInstance& f, int k) {
    const double h = 1e-3;
    f.check(f.set_real(testing_support::input_references(f), testing_support::inputs_of(braking_motion(k, h))), "inputs");
    f.check(f.do_step(k * h, h), "doStep");
    const auto refs = testing_support::output_references(f);
    std::vector<double> out(refs.size());
    f.check(f.get_real(refs, out), "outputs");
    return out;
}

bool all_same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (!same_bits(a[k], b[k])) return false;
    return true;
}

std::string messages(const FmuInstance& f) {
    std::string all;
    for (const auto& m : f.messages()) all += m + "\n";
    return all;
}

TEST_P(FmuTest, TruckRunThroughTheFmuEqualsTheInProcessRunBitForBit) {
    const auto in_process = dir_ / "in_process";
    const auto r1 = run_cli("run -q " + scenario("coupled").string() + " -o " + in_process.string());
    ASSERT_EQ(r1.exit_code, 0) << r1.output;
    const auto fmu = build_fmu(scenario("cargo"), "cargo");

    const auto through = dir_ / "through_fmu";
    const auto r2 = run_cli("run -q " + scenario("coupled", "granular", "transport = \"fmu\"\nfmu = \"cargo.fmu\"").string() +
                            " -o " + through.string());
    ASSERT_EQ(r2.exit_code, 0) << r2.output;
    // the same model on both sides of the interface, the motion as the same doubles: identical files
    EXPECT_EQ(read_file(through / "cargo_wrench.csv"), read_file(in_process / "cargo_wrench.csv"));
    EXPECT_EQ(read_file(through / "timeseries.csv"), read_file(in_process / "timeseries.csv"));
    EXPECT_NE(read_file(through / "cosim.json").find("\"transport\": \"fmu\""), std::string::npos);
}

// The reduced cargo (docs/models/reduced_cargo.md) as a real-time FMU: the same model inside it as
// in process, so the truck's run through it is the in-process run bit for bit; and its bed moves
// (the braking leans the apparent gravity past the repose), so the exchanged wrench is not zero.
TEST_P(FmuTest, AReducedCargoRunsThroughTheFmuAsInProcess) {
    const auto in_process = dir_ / "reduced_in_process";
    const auto r1 = run_cli("run -q " + scenario("reduced_coupled", "reduced").string() + " -o " + in_process.string());
    ASSERT_EQ(r1.exit_code, 0) << r1.output;
    const auto fmu = build_fmu(scenario("reduced", "reduced"), "reduced");
    const auto through = dir_ / "reduced_through_fmu";
    const auto r2 = run_cli("run -q " +
                            scenario("reduced_coupled", "reduced", "transport = \"fmu\"\nfmu = \"reduced.fmu\"").string() +
                            " -o " + through.string());
    ASSERT_EQ(r2.exit_code, 0) << r2.output;
    EXPECT_EQ(read_file(through / "cargo_wrench.csv"), read_file(in_process / "cargo_wrench.csv"));
    EXPECT_EQ(read_file(through / "timeseries.csv"), read_file(in_process / "timeseries.csv"));
    const std::string wrench = read_file(in_process / "cargo_wrench.csv");
    EXPECT_NE(read_file(in_process / "cosim.json").find("\"cargo_model\": \"reduced\""), std::string::npos);
    // the applied force along x (cargo less twin): the flowing bed's inertia, about 0.8 m/s^2 of
    // relative acceleration on 150 kg while the braking leans the apparent gravity past the repose
    double peak = 0.0;
    std::istringstream rows(wrench);
    std::string row;
    std::getline(rows, row);  // the header
    while (std::getline(rows, row)) {
        std::vector<double> cells;
        std::istringstream in(row);
        for (std::string cell; std::getline(in, cell, ',');) cells.push_back(std::stod(cell));
        ASSERT_GT(cells.size(), 13u) << row;
        peak = std::max(peak, std::abs(cells[13]));
    }
    EXPECT_GT(peak, 20.0) << "the reduced bed did not move";
}

TEST_P(FmuTest, DrivenWithABrakingRunsTankMotionTheFmuGivesItsCargoWrenchBitForBit) {
    const auto file = scenario("braking");
    const auto fmu = build_fmu(file, "cargo");  // settles, and caches the settled state

    // the braking run in process, its exchange intervals recorded (the settled state from the cache)
    const auto s = scenario::load_scenario(file);
    const auto model = setup::make_cargo_model(s, setup::make_settled_cargo(s, true));
    cosim::RecordingCargo cargo(*model);
    auto vehicle = *s.vehicle;
    const auto properties = cargo.properties();
    vehicle.truck.tank.cargo = cosim::equivalent_rigid_body(properties, vehicle.truck.tank.reference_point);
    cosim::Coupler coupler(cargo, cosim::CouplerConfig{}, properties);
    vehicle::Truck truck(vehicle.truck);
    coupler.hold_initial_wrench(truck);
    vehicle::Manoeuvre manoeuvre(truck, vehicle.manoeuvre, vehicle.driver);
    while (coupler.advance_interval(truck, manoeuvre)) {
    }
    ASSERT_GT(cargo.intervals.size(), 150u);

    // the FMU driven with the same motion, sent at each interval's end as the vehicle gives it
    FmuInstance f(fmu, "replay");
    initialise(f, cargo.intervals.front().begin, true);
    const auto inputs = testing_support::input_references(f), outputs = testing_support::output_references(f);
    for (std::size_t k = 0; k < cargo.intervals.size(); ++k) {
        const auto& iv = cargo.intervals[k];
        f.check(f.set_real(inputs, testing_support::inputs_of(iv.end)), "inputs");
        f.check(f.do_step(iv.t_begin, iv.t_end - iv.t_begin), "doStep");
        std::vector<double> out(outputs.size());
        f.check(f.get_real(outputs, out), "outputs");
        const Wrench& w = cargo.wrenches[k];
        const Wrench rigid = cargo::mean_rigid_cargo_wrench(properties, iv, Vec3(0, 0, -standard_gravity));
        const double expected[] = {w.force.x(),     w.force.y(),     w.force.z(),     w.torque.x(),
                                   w.torque.y(),    w.torque.z(),    rigid.force.x(), rigid.force.y(),
                                   rigid.force.z(), rigid.torque.x(), rigid.torque.y(), rigid.torque.z()};
        for (int c = 0; c < 12; ++c)
            ASSERT_TRUE(same_bits(out[c], expected[c]))
                << "interval " << k << " ending at " << iv.t_end << " s, output " << c << ": " << out[c]
                << " != " << expected[c];
    }
}

TEST_P(FmuTest, SaveStepRestoreStepGivesIdenticalOutputs) {
    FmuInstance f(build_fmu(scenario("cargo"), "cargo"), "state");
    initialise(f, braking_motion(0, 1e-3));
    for (int k = 0; k < 20; ++k) braking_step(f, k);
    void* state = nullptr;
    f.check(f.get_state(&state), "get state");
    std::vector<std::uint8_t> bytes;
    f.check(f.serialize_state(state, bytes), "serialize");
    std::vector<std::vector<double>> first;
    for (int k = 20; k < 40; ++k) first.push_back(braking_step(f, k));

    // the state held by the master
    f.check(f.set_state(state), "set state");
    for (int k = 20; k < 40; ++k) ASSERT_TRUE(all_same_bits(braking_step(f, k), first[k - 20])) << "step " << k;
    // and the same state through its bytes
    void* copy = nullptr;
    f.check(f.deserialize_state(bytes, &copy), "deserialize");
    f.check(f.set_state(copy), "set deserialised state");
    for (int k = 20; k < 40; ++k) ASSERT_TRUE(all_same_bits(braking_step(f, k), first[k - 20])) << "step " << k;
    // get into an existing state reuses it (the standard allows that) and still restores
    f.check(f.get_state(&state), "get state again");
    const auto again = braking_step(f, 40);
    f.check(f.set_state(state), "set state");
    EXPECT_TRUE(all_same_bits(braking_step(f, 40), again));
    f.check(f.free_state(&state), "free state");
    f.check(f.free_state(&copy), "free copy");
    EXPECT_EQ(state, nullptr);
}

TEST_P(FmuTest, MisuseGetsAnErrorWithAMessageNotACrash) {
    FmuInstance f(build_fmu(scenario("cargo"), "cargo"), "misuse");
    const auto inputs = testing_support::input_references(f);
    const auto expect_error = [&](Status s, const std::string& pattern) {
        EXPECT_EQ(s, Status::error) << messages(f);
        EXPECT_TRUE(std::regex_search(messages(f), std::regex(pattern))) << messages(f);
        f.clear_messages();
    };
    // doStep before initialisation
    expect_error(f.do_step(0.0, 1e-3), "doStep is not allowed: the instance is instantiated");
    // unknown value references, on get and set
    std::uint32_t unknown = 9999;
    double value = 0.0;
    expect_error(f.get_real({&unknown, 1}, {&value, 1}), "no variable has value reference 9999");
    expect_error(f.set_real({&unknown, 1}, {&value, 1}), "no variable has value reference 9999");
    // an output cannot be set
    const std::uint32_t force = f.value_reference("cargo.force.x");
    expect_error(f.set_real({&force, 1}, {&value, 1}), "cargo.force.x .* cannot be set");
    // NaN and infinite inputs are refused, naming the input; the input keeps its value
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    expect_error(f.set_real({&inputs[0], 1}, {&nan, 1}), "tank.position.x = nan: expected a finite number");
    expect_error(f.set_real({&inputs[3], 1}, {&inf, 1}), "tank.velocity.x = inf: expected a finite number");
    initialise(f, braking_motion(0, 1e-3));
    // a quaternion that is not a unit one
    const double two = 2.0, one = 1.0;
    ASSERT_EQ(f.set_real({&inputs[15], 1}, {&two, 1}), Status::ok);
    expect_error(f.do_step(0.0, 1e-3), "tank.orientation = \\(2, 0, 0, 0\\) has norm 2: expected a unit quaternion");
    ASSERT_EQ(f.set_real({&inputs[15], 1}, {&one, 1}), Status::ok);
    // a communication step that is not a whole number of exchange intervals, or at the wrong time
    expect_error(f.do_step(0.0, 1.5e-3), "communication step 0.0015 s is not a whole multiple of the exchange interval 0.001 s");
    expect_error(f.do_step(0.0, 0.0), "communication step 0 s is not a whole multiple");
    expect_error(f.do_step(0.5, 1e-3), "currentCommunicationPoint 0.5 s is not the FMU's time 0 s");
    // a parameter after initialisation, a thread count out of range
    const std::uint32_t threads = f.value_reference("threads");
    const std::int32_t zero = 0;
    expect_error(f.set_int({&threads, 1}, {&zero, 1}), "threads = 0: expected 1 to 1024");
    // none of it hurt the instance: it steps, and its outputs are finite
    const auto out = braking_step(f, 0);
    for (double x : out) EXPECT_TRUE(std::isfinite(x));
    EXPECT_TRUE(f.messages().empty()) << messages(f);
    // after terminate, stepping is refused again
    f.check(f.terminate(), "terminate");
    expect_error(f.do_step(1e-3, 1e-3), "doStep is not allowed: the instance is terminated");
}

TEST_P(FmuTest, AnInstantiationTokenOfAnotherFmuIsRefused) {
    const auto fmu = build_fmu(scenario("cargo"), "cargo");
    // another FMU's description with this FMU's resources: the binary must notice
    fmi::TemporaryFolder folder("cargodyn-fmu-test-");
    fmi::extract_archive(fmu, folder.path());
    const auto description = folder.path() / "modelDescription.xml";
    std::string xml = read_file(description);
    xml = std::regex_replace(xml, std::regex("(instantiationToken|guid)=\"\\{[0-9a-f-]+\\}\""),
                             "$1=\"{00000000-0000-4000-8000-000000000000}\"");
    std::ofstream(description) << xml;
    const auto forged = dir_ / "forged.fmu";
    fmi::write_archive(folder.path(), forged);
    try {
        FmuInstance f(forged, "forged");
        FAIL() << "instantiated with a wrong token";
    } catch (const ProtocolError& e) {
        EXPECT_NE(std::string(e.what()).find("instantiation token \"{00000000-0000-4000-8000-000000000000}\" is not this FMU's"),
                  std::string::npos)
            << e.what();
    }
}

TEST_P(FmuTest, TwoInstancesInOneProcessAreIndependent) {
    const auto fmu = build_fmu(scenario("cargo"), "cargo");
    // a braking one and one at rest, stepped in turns
    FmuInstance braking(fmu, "braking"), resting(fmu, "resting");
    initialise(braking, braking_motion(0, 1e-3));
    initialise(resting, TankMotion{});
    std::vector<std::vector<double>> a, b;
    for (int k = 0; k < 30; ++k) {
        a.push_back(braking_step(braking, k));
        resting.check(resting.do_step(k * 1e-3, 1e-3), "doStep");
        const auto refs = testing_support::output_references(resting);
        std::vector<double> out(refs.size());
        resting.check(resting.get_real(refs, out), "outputs");
        b.push_back(out);
    }
    // each equals a lone instance driven the same way
    FmuInstance alone(fmu, "alone");
    initialise(alone, braking_motion(0, 1e-3));
    for (int k = 0; k < 30; ++k) ASSERT_TRUE(all_same_bits(braking_step(alone, k), a[k])) << "step " << k;
    // and the one at rest carries its weight: F_z = -m g within the settled bed's residual motion
    const std::uint32_t mass_ref = braking.value_reference("cargo.mass");
    double mass = 0.0;
    braking.check(braking.get_real({&mass_ref, 1}, {&mass, 1}), "mass");
    EXPECT_NEAR(b.back()[2], -mass * standard_gravity, 0.01 * mass * standard_gravity);
}

TEST_P(FmuTest, AStepOfSeveralExchangeIntervalsIsSubSteppedWithTheAccelerationHeld) {
    const auto fmu = build_fmu(scenario("rigid", "rigid"), "rigid");
    // the rigid cargo: the exact wrench m (g - a) under the held deceleration, over one long step
    FmuInstance f(fmu, "rigid");
    initialise(f, braking_motion(20, 1e-3));
    const auto refs = testing_support::output_references(f);
    f.check(f.do_step(0.0, 4e-3), "doStep of four intervals");
    std::vector<double> out(refs.size());
    f.check(f.get_real(refs, out), "outputs");
    const std::uint32_t mass_ref = f.value_reference("cargo.mass");
    double mass = 0.0;
    f.check(f.get_real({&mass_ref, 1}, {&mass, 1}), "mass");
    EXPECT_NEAR(out[0], 6.0 * mass, 1e-9 * mass);  // decelerating: the load pushes forward
    EXPECT_NEAR(out[2], -standard_gravity * mass, 1e-9 * mass);
    for (int c = 0; c < 6; ++c) EXPECT_TRUE(same_bits(out[c], out[c + 6])) << c;  // the rigid twin is the cargo
    const std::uint32_t time_ref = f.value_reference("time");
    double t = 0.0;
    f.check(f.get_real({&time_ref, 1}, {&t, 1}), "time");
    EXPECT_EQ(t, 4e-3);
}

TEST_P(FmuTest, APortableFmuCarriesEveryLibraryItsBinaryNeedsButGlibcs) {
    const auto fmu = dir_ / "portable.fmu";
    const auto r = run_cli(fmt::format("fmu {} -o {} --fmi {} --portable", scenario("cargo").string(), fmu.string(), GetParam()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("bundled beside the binary: "), std::string::npos) << r.output;
    fmi::TemporaryFolder folder("cargodyn-fmu-test-");
    fmi::extract_archive(fmu, folder.path());
    const auto binaries = folder.path() / "binaries" / fmi::platform_folder(GetParam());
    // as the dynamic loader resolves them: every library but glibc's from the FMU's own folder
    FILE* pipe = popen(("ldd " + (binaries / "cargodyn_cargo.so").string()).c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char line[1024];
    int resolved_inside = 0;
    while (std::fgets(line, sizeof line, pipe)) {
        std::istringstream fields(line);
        std::string name, arrow, path;
        fields >> name >> arrow >> path;
        if (arrow != "=>") continue;
        const bool glibc = std::regex_search(name, std::regex("^(ld-linux|libc|libm|libdl|libpthread|librt|libmvec)\\.so"));
        if (glibc) continue;
        EXPECT_EQ(path.rfind(binaries.string(), 0), 0u) << name << " resolves to " << path;
        ++resolved_inside;
    }
    pclose(pipe);
    EXPECT_GE(resolved_inside, 5);  // libstdc++, libgomp, libfmt, libtomlplusplus, ... at least
    FmuInstance f(fmu, "portable");
    initialise(f, braking_motion(0, 1e-3));
    EXPECT_TRUE(std::isfinite(braking_step(f, 0)[0]));
}

TEST_P(FmuTest, ALiquidCargoCarriesItsWeightAndRestoresItsState) {
    // a small SPH cargo served to a master: [coupling] instead of [motion] or [vehicle]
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
[coupling]
exchange_interval = 0.001
)");
    FmuInstance f(build_fmu(file, "liquid"), "liquid");
    initialise(f, TankMotion{});
    const auto refs = testing_support::output_references(f);
    const auto step = [&](int k) {
        f.check(f.do_step(k * 1e-3, 1e-3), "doStep");
        std::vector<double> out(refs.size());
        f.check(f.get_real(refs, out), "outputs");
        return out;
    };
    double mean_fz = 0.0;
    for (int k = 0; k < 20; ++k) mean_fz += step(k)[2] / 20;
    const std::uint32_t mass_ref = f.value_reference("cargo.mass");
    double mass = 0.0;
    f.check(f.get_real({&mass_ref, 1}, {&mass, 1}), "mass");
    // the settled water weighs m g on its tank; 5 %: the weakly compressible fluid (c = 10 m/s)
    // still rings after 0.1 s of settling
    EXPECT_NEAR(mean_fz, -mass * standard_gravity, 0.05 * mass * standard_gravity);
    void* state = nullptr;
    f.check(f.get_state(&state), "get state");
    std::vector<std::vector<double>> first;
    for (int k = 20; k < 25; ++k) first.push_back(step(k));
    f.check(f.set_state(state), "set state");
    for (int k = 20; k < 25; ++k) EXPECT_TRUE(all_same_bits(step(k), first[k - 20])) << "step " << k;
    f.check(f.free_state(&state), "free state");
}

TEST(FmuDocs, ListEveryVariableWithItsValueReference) {
    // docs/fmu.md's table rows start "| VR | `NAME` |"
    const std::string doc = read_file(fs::path(CARGODYN_SOURCE_DIR) / "docs" / "fmu.md");
    for (const auto& v : fmu::variables())
        EXPECT_NE(doc.find("| " + std::to_string(v.value_reference) + " | `" + v.name + "` |"), std::string::npos)
            << v.name << " (" << v.value_reference << ") is not in docs/fmu.md's table";
}

INSTANTIATE_TEST_SUITE_P(Fmi, FmuTest, ::testing::Values(3, 2),
                         [](const auto& info) { return info.param == 3 ? "Fmi3" : "Fmi2"; });

}  // namespace
}  // namespace cargodyn
