// Vehicle alone (rigid cargo): wall-clock cost per simulated second, and the real-time factor,
// for the two shipped manoeuvres. Issue 3 asks for >= 50x faster than real time.
// Results: docs/benchmarks.md (vehicle section).

#include <benchmark/benchmark.h>

#include "cargodyn/scenario/vehicle_tables.hpp"
#include "cargodyn/vehicle/manoeuvre.hpp"

namespace {

void run_scenario(benchmark::State& state, const char* file) {
    const auto s = cargodyn::scenario::load_vehicle_scenario(std::string(CARGODYN_SOURCE_DIR "/scenarios/") + file);
    double simulated = 0.0;
    long steps = 0;
    for (auto _ : state) {
        const auto r = cargodyn::vehicle::run_manoeuvre(s.truck, s.manoeuvre, s.driver);
        simulated += r.summary.duration;
        steps += static_cast<long>(r.summary.duration / s.truck.timestep + 0.5);
        benchmark::DoNotOptimize(r.summary.peak_roll_angle);
    }
    state.counters["real_time_factor"] =
        benchmark::Counter(simulated, benchmark::Counter::kIsRate);  // simulated s per wall s
    state.counters["steps_per_second"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
}

void BM_DoubleLaneChange15(benchmark::State& state) {
    run_scenario(state, "vehicle_lane_change_15_rigid.toml");
}
void BM_BrakingLoadCase3(benchmark::State& state) {
    run_scenario(state, "vehicle_braking_lc3_rigid.toml");
}
BENCHMARK(BM_DoubleLaneChange15)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BrakingLoadCase3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
