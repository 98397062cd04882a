// A checkpoint of a coupled run restarts to the same result: braking at load case 3 with a small
// granular cargo and the path-following driver, saved after 0.3 s (truck: Truck::save_state;
// coupler and cargo: Coupler::save_state; the manoeuvre with its driver and monitors: copied, it
// is a plain value), run on to 0.5 s; then fresh truck, cargo model and coupler are restored
// from the checkpoint and run to the same time. Saved on an exchange point, and one vehicle step
// into an interval (the coupler's interval end is a time, so the restart finishes that interval).
// Reference: the uninterrupted run. Tolerance: none, every bit of the exchanged wrenches and of
// the truck's final state must match (the restart takes the steps the run would have taken).

#include "cargodyn/vehicle/manoeuvre.hpp"

#include <gtest/gtest.h>

#include "support/measured.hpp"
#include "validation/cosim/cosim_scene.hpp"
#include <bit>
#include <cmath>
#include <cstdint>
#include <omp.h>

namespace cargodyn {
namespace {

bool same_bits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool same_bits(const Vec3& a, const Vec3& b) {
    return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (!same_bits(a[k], b[k])) return false;
    return true;
}

/// Whole exchange intervals until the truck reaches `until` [s].
void run_intervals(vehicle::Truck& truck, vehicle::Manoeuvre& manoeuvre, cosim::Coupler& coupler, double until) {
    while (truck.time() < until - 1e-9 && coupler.advance_interval(truck, manoeuvre)) {
    }
}

/// Vehicle steps alone, without an exchange: stops inside an interval.
void run_steps(vehicle::Truck& truck, vehicle::Manoeuvre& manoeuvre, int steps) {
    for (int k = 0; k < steps; ++k) {
        manoeuvre.before_step(truck);
        truck.step();
        manoeuvre.after_step(truck);
    }
}

/// Run to 0.3 s (and `extra_steps` into the next interval), save, run on to 0.5 s; restore into
/// fresh objects and run to 0.5 s again: every exchange after the save and the end state agree.
void expect_restart_bit_for_bit(int extra_steps) {
    omp_set_num_threads(1);
    constexpr double save_at = 0.3, end_at = 0.5;  // [s]
    const cargo::ParticleCargo settled = test::make_granular_cargo({});
    const vehicle::ManoeuvreConfig braking = test::short_braking(1.0, 0.1, 3);
    const cosim::CouplerConfig config;

    cargo::GranularCargoModel cargo(std::make_unique<cargo::ParticleCargo>(settled));
    const cargo::CargoProperties properties = cargo.properties();
    const vehicle::TruckParameters parameters = test::coupled_truck(test::truck_18t(), properties);

    // the uninterrupted run, with a checkpoint on the way
    vehicle::Truck truck(parameters);
    vehicle::Manoeuvre manoeuvre(truck, braking, vehicle::DriverParameters{});
    cosim::Coupler coupler(cargo, config, properties);
    run_intervals(truck, manoeuvre, coupler, save_at);
    run_steps(truck, manoeuvre, extra_steps);
    const vehicle::TruckState truck_saved = truck.save_state();
    const cosim::CouplerState coupler_saved = coupler.save_state();
    const vehicle::Manoeuvre manoeuvre_saved = manoeuvre;
    const std::size_t records_saved = coupler.records().size();
    run_intervals(truck, manoeuvre, coupler, end_at);
    const vehicle::TruckState truck_end = truck.save_state();

    // the restart: new objects, the cargo model built from the unmoved settled state
    cargo::GranularCargoModel cargo_restarted(std::make_unique<cargo::ParticleCargo>(settled));
    vehicle::Truck truck_restarted(parameters);
    cosim::Coupler coupler_restarted(cargo_restarted, config, properties);
    truck_restarted.restore_state(truck_saved);
    coupler_restarted.restore_state(coupler_saved);
    vehicle::Manoeuvre manoeuvre_restarted = manoeuvre_saved;
    run_intervals(truck_restarted, manoeuvre_restarted, coupler_restarted, end_at);
    const vehicle::TruckState restarted_end = truck_restarted.save_state();

    const auto& a = coupler.records();
    const auto& b = coupler_restarted.records();
    ASSERT_EQ(b.size(), a.size() - records_saved);
    ASSERT_GT(b.size(), 150u);
    for (std::size_t k = 0; k < b.size(); ++k) {
        const cosim::ExchangeRecord& ra = a[records_saved + k];
        ASSERT_TRUE(same_bits(ra.time, b[k].time)) << "interval " << k;
        ASSERT_TRUE(same_bits(ra.cargo.force, b[k].cargo.force) &&
                    same_bits(ra.cargo.torque, b[k].cargo.torque) &&
                    same_bits(ra.applied.force, b[k].applied.force))
            << "interval " << k << " after the restart, t = " << ra.time << ": "
            << ra.cargo.force.transpose() << " vs " << b[k].cargo.force.transpose();
    }
    // the first exchange after a mid-interval save closes the interval it was saved in
    if (extra_steps > 0) EXPECT_GT(b.front().time - truck_saved.time, 0.0);
    EXPECT_TRUE(same_bits(truck_end.time, restarted_end.time));
    EXPECT_TRUE(same_bits(truck_end.qpos, restarted_end.qpos));
    EXPECT_TRUE(same_bits(truck_end.qvel, restarted_end.qvel));
    EXPECT_TRUE(same_bits(cargo.time(), cargo_restarted.time()));
    const auto result = manoeuvre.finish(truck);
    const auto result_restarted = manoeuvre_restarted.finish(truck_restarted);
    EXPECT_TRUE(same_bits(result.samples.back().steering_angle, result_restarted.samples.back().steering_angle));
    EXPECT_TRUE(same_bits(result.summary.peak_pitch_angle, result_restarted.summary.peak_pitch_angle));
    // the part compared is not at rest: the truck is braking and the cargo surging
    EXPECT_LT(truck_end.qvel[0], truck_saved.qvel[0] - 0.5);
    if (!::testing::Test::HasFailure())
        test::record_measuredf("identical wrenches (%zu intervals), qpos, qvel and driver state",
                               b.size());
}

TEST(CoupledCheckpoint, RestartOnAnExchangePointGivesTheUninterruptedRunBitForBit) {
    expect_restart_bit_for_bit(0);
}

TEST(CoupledCheckpoint, RestartInsideAnIntervalGivesTheUninterruptedRunBitForBit) {
    expect_restart_bit_for_bit(1);
}

}  // namespace
}  // namespace cargodyn
