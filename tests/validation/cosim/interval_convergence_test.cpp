// Convergence of the coupled run with the exchange interval H = 1, 0.5, 0.25 ms. The truck steps at
// 0.25 ms and the cargo at 0.125 ms in every run, so the runs differ only in the exchange.
// Reference: the scheme (docs/cosim.md) holds the mean wrench of an interval over the next one, a
// delay of about 1.5 H of what is exchanged explicitly: first order, so the difference between the
// runs at H and H/2 must halve from H = 1 ms to H = 0.5 ms; the observed order is
// p = log2(d(1, 0.5) / d(0.5, 0.25)), d the root mean square of the differences over the samples
// of the window (the L2 norm). The largest difference (the max norm) is a poor measure here: the
// differences carry the truck's ~40 Hz pitch oscillation, and which of its peaks is largest
// depends on its phase (from the steady start the max norm gave p = 1.32 for pitch to 0.2 s,
// where the L2 norm gives 1.02).
// Two cargos:
// - a 2 t sphere held by its walls with the whole wrench exchanged: a smooth cargo, the scheme's
//   order alone (measured p = 0.98, 1.00, 1.00 for pitch, speed and front axle load). Tolerance 0.1.
// - the small granular cargo (65 spheres, 5.4 t) with the rigid split, braking at load case 3 for
//   1 s. Before the surge (to 0.2 s, 0.1 s into the brake ramp) measured p = 1.02, 1.00, 1.00 for
//   pitch, speed and front load. Tolerance 0.1, the issue's; the window matters: to 0.25 s
//   p = 1.07 / 1.02 / 1.06, to 0.15 s (mid-ramp, where the differences are a few samples of
//   the oscillation) 0.86 / 0.91 / 0.80. Over the whole second the differences carry a second
//   part that is not smooth in H: the collisions and stick-slip of the surging particles happen
//   a little earlier or later (the granular motion amplifies small changes), so no order can be
//   read off there (printed, not asserted). What holds over the whole run is that the result has
//   converged in H: at H = 0.5 ms its largest difference from H = 0.25 ms is below 2.5e-3 of the
//   entry speed, 2 % of the peak pitch and 1.5 % of the static front axle load (measured 1.9e-3,
//   0.9 % and 0.8 %).
#include <gtest/gtest.h>

#include "support/measured.hpp"
#include "validation/cosim/cosim_scene.hpp"
#include <cmath>
#include <cstdio>
#include <omp.h>

namespace cargodyn {
namespace {

struct Differences {
    double pitch = 0.0, speed = 0.0, front_load = 0.0;
};

enum class Norm { largest, root_mean_square };

/// The differences of samples at times up to `until` [s], in `norm`.
Differences differences(const test::CoupledRun& a, const test::CoupledRun& b, double until,
                        Norm norm) {
    Differences d;
    EXPECT_EQ(a.result.samples.size(), b.result.samples.size());
    const std::size_t n = std::min(a.result.samples.size(), b.result.samples.size());
    const auto add = [norm](double& to, double difference) {
        to = norm == Norm::largest ? std::max(to, std::abs(difference))
                                   : to + difference * difference;
    };
    std::size_t count = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const vehicle::Sample& x = a.result.samples[k];
        const vehicle::Sample& y = b.result.samples[k];
        EXPECT_DOUBLE_EQ(x.time, y.time);
        if (x.time > until + 1e-9) break;
        add(d.pitch, x.cardan.y() - y.cardan.y());
        add(d.speed, x.speed - y.speed);
        add(d.front_load, test::front_axle_load(x) - test::front_axle_load(y));
        ++count;
    }
    if (norm == Norm::root_mean_square && count > 0) {
        for (double* v : {&d.pitch, &d.speed, &d.front_load}) *v = std::sqrt(*v / count);
    }
    return d;
}

double order(double coarse, double fine) { return std::log2(coarse / fine); }

struct Orders {
    double pitch, speed, front_load;
};

Orders orders(const std::vector<test::CoupledRun>& runs, double until, const char* label) {
    const Differences c = differences(runs[0], runs[1], until, Norm::root_mean_square);
    const Differences f = differences(runs[1], runs[2], until, Norm::root_mean_square);
    const Orders p{order(c.pitch, f.pitch), order(c.speed, f.speed),
                   order(c.front_load, f.front_load)};
    std::printf(
        "%s, rms: d(1, 0.5 ms) / d(0.5, 0.25 ms): pitch %.3g / %.3g rad (p = %.2f), speed %.3g / "
        "%.3g m/s (p = %.2f), front load %.3g / %.3g N (p = %.2f)\n",
        label, c.pitch, f.pitch, p.pitch, c.speed, f.speed, p.speed, c.front_load, f.front_load,
        p.front_load);
    return p;
}

std::vector<test::CoupledRun> runs_at_three_intervals(const cargo::ParticleCargo& settled,
                                                      bool rigid_split,
                                                      const vehicle::ManoeuvreConfig& braking) {
    vehicle::TruckParameters truck = test::truck_18t();
    truck.timestep = 2.5e-4;
    std::vector<test::CoupledRun> runs;
    for (double h : {1e-3, 5e-4, 2.5e-4}) {
        cargo::GranularCargoModel cargo(std::make_unique<cargo::ParticleCargo>(settled));
        cosim::CouplerConfig config;
        config.exchange_interval = h;
        config.rigid_split = rigid_split;
        runs.push_back(test::run_coupled(truck, cargo, config, braking));
    }
    return runs;
}

TEST(Coupler, WholeWrenchExchangeConvergesFirstOrderInTheInterval) {
    omp_set_num_threads(1);
    constexpr double expected_order = 1.0, tolerance = 0.1;
    test::SphereCargoSpec sphere;
    sphere.mass = 2000.0;
    sphere.dt = 1.25e-4;  // divides every interval
    const vehicle::ManoeuvreConfig braking = test::short_braking(0.6, 0.1, 3);
    const auto runs = runs_at_three_intervals(test::make_sphere_cargo(sphere), false, braking);
    const Orders p = orders(runs, braking.time_limit, "sphere, whole wrench");
    EXPECT_NEAR(p.pitch, expected_order, tolerance);
    EXPECT_NEAR(p.speed, expected_order, tolerance);
    EXPECT_NEAR(p.front_load, expected_order, tolerance);
    test::record_measuredf("pitch %.2f, speed %.2f, front axle load %.2f", p.pitch, p.speed,
                           p.front_load);
}

TEST(Coupler, ConvergesFirstOrderInTheInterval) {
    omp_set_num_threads(1);
    constexpr double expected_order = 1.0, tolerance = 0.1;
    constexpr double speed_tolerance = 2.5e-3;  // x entry speed, whole run
    constexpr double before_surge = 0.2;        // [s]
    const vehicle::ManoeuvreConfig braking = test::short_braking(1.0, 0.1, 3);
    const auto runs = runs_at_three_intervals(test::make_granular_cargo({}), true, braking);

    const Orders early = orders(runs, before_surge, "granular, to 0.2 s");
    EXPECT_NEAR(early.pitch, expected_order, tolerance);
    EXPECT_NEAR(early.speed, expected_order, tolerance);
    EXPECT_NEAR(early.front_load, expected_order, tolerance);

    (void)orders(runs, braking.time_limit, "granular, to 1 s");  // printed, not asserted
    const Differences whole = differences(runs[1], runs[2], braking.time_limit, Norm::largest);
    const double peak_pitch = runs[2].result.summary.peak_pitch_angle;
    const double static_front = test::front_axle_load(runs[2].result.samples.front());
    std::printf("granular, to 1 s, H = 0.5 vs 0.25 ms: speed %.2g of the entry speed, pitch %.2g of "
                "its peak, front load %.2g of its static value\n",
                whole.speed / braking.entry_speed, whole.pitch / peak_pitch, whole.front_load / static_front);
    EXPECT_LT(whole.speed, speed_tolerance * braking.entry_speed);
    EXPECT_LT(whole.pitch, 0.02 * peak_pitch);
    EXPECT_LT(whole.front_load, 0.015 * static_front);
    test::record_measuredf("pitch %.2f, speed %.2f, front axle load %.2f; over 1 s %.2g, %.1f %%, "
                           "%.1f %%",
                           early.pitch, early.speed, early.front_load,
                           whole.speed / braking.entry_speed, 100.0 * whole.pitch / peak_pitch,
                           100.0 * whole.front_load / static_front);
}

}  // namespace
}  // namespace cargodyn
