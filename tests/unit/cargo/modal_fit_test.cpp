// The sloshing-mode fit (modal_fit.hpp) recovers the modes that generated a synthetic record: the
// first two lateral modes of a rectangular tank by linear potential theory (Abramson 1966, NASA
// SP-106, ch. 6), L = 4.8 m, h = 0.99 m, m = 10000 kg, zeta = 0.01 and 0.05. The records are
// integrated here by RK4 with 20 sub-steps per sample (omega h <= 1.1e-3), independently of the
// fit's exact discretisation; noise-free fits match them to about 1e-13.
#include "cargodyn/cargo/modal_fit.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/core/types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

namespace cargodyn::cargo {
namespace {

constexpr double tank_length = 4.8;      // L along e [m]
constexpr double depth = 0.99;           // h [m]
constexpr double liquid_mass = 10000.0;  // m [kg]
constexpr double dt = 0.005;             // 200 Hz [s]

struct TheoryMode {
    double omega;   // [rad/s]
    double zeta;    // [-]
    double mass;    // [kg]
    double height;  // above the centre of gravity [m]
};

/// Mode n = 1, 2, ... of the rectangular tank: k_n = (2n-1) pi / L.
TheoryMode rectangular_tank_mode(int n, double zeta) {
    const double odd = 2.0 * n - 1.0;
    const double k = odd * std::numbers::pi / tank_length;
    const double t = std::tanh(k * depth);
    return {std::sqrt(standard_gravity * k * t), zeta,
            liquid_mass * 8.0 * t /
                (odd * odd * odd * std::pow(std::numbers::pi, 3) * depth / tank_length),
            0.5 * depth - 2.0 / k * std::tanh(0.5 * k * depth)};
}

std::vector<TheoryMode> tank_modes() {
    return {rectangular_tank_mode(1, 0.01), rectangular_tank_mode(2, 0.05)};
}

std::vector<double> theory_frequencies(double factor) {
    std::vector<double> omega;
    for (const TheoryMode& mode : tank_modes()) omega.push_back(factor * mode.omega);
    return omega;
}

/// Braking pulse: a ramps to 2 m/s^2 over 0.2 s, holds 1 s, ramps back over 0.2 s, then 15 s of
/// free decay.
std::vector<double> braking_pulse() {
    std::vector<double> a;
    for (int k = 0; k <= 3280; ++k) {
        const double t = k * dt;
        a.push_back(t < 0.2 ? 10.0 * t : t < 1.2 ? 2.0 : t < 1.4 ? 2.0 - 10.0 * (t - 1.2) : 0.0);
    }
    return a;
}

/// Linear chirp of 1 m/s^2 from 0.1 to 1 Hz over 10000 samples, across both modes (0.31, 0.68 Hz).
std::vector<double> swept_sine() {
    std::vector<double> a;
    const double duration = 9999 * dt;
    for (int k = 0; k < 10000; ++k) {
        const double t = k * dt;
        a.push_back(std::sin(2.0 * std::numbers::pi * (0.1 * t + 0.45 * t * t / duration)));
    }
    return a;
}

/// The record the modes give for the sampled acceleration, taken linear between samples as the
/// fit assumes; starts from rest.
ModalRecord synthesise(const std::vector<TheoryMode>& modes, const std::vector<double>& a) {
    constexpr int substeps = 20;
    const double h = dt / substeps;
    ModalRecord record;
    record.dt = dt;
    record.acceleration = a;
    record.force.assign(a.size(), 0.0);
    record.moment.assign(a.size(), 0.0);
    for (const TheoryMode& mode : modes) {
        const auto q_ddot = [&](double a_now, double q, double v) {
            return -a_now - 2.0 * mode.zeta * mode.omega * v - mode.omega * mode.omega * q;
        };
        double q = 0.0;
        double v = 0.0;
        for (std::size_t k = 0; k < a.size(); ++k) {
            const double acceleration = q_ddot(a[k], q, v);
            record.force[k] -= mode.mass * acceleration;
            record.moment[k] +=
                -mode.height * mode.mass * acceleration + mode.mass * standard_gravity * q;
            if (k + 1 == a.size()) break;
            const auto at = [&](double s) { return a[k] + (a[k + 1] - a[k]) * s / dt; };
            for (int i = 0; i < substeps; ++i) {
                const double s = i * h;
                const double k1q = v, k1v = q_ddot(at(s), q, v);
                const double k2q = v + 0.5 * h * k1v,
                             k2v = q_ddot(at(s + 0.5 * h), q + 0.5 * h * k1q, k2q);
                const double k3q = v + 0.5 * h * k2v,
                             k3v = q_ddot(at(s + 0.5 * h), q + 0.5 * h * k2q, k3q);
                const double k4q = v + h * k3v, k4v = q_ddot(at(s + h), q + h * k3q, k4q);
                q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
                v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            }
        }
    }
    return record;
}

double rms(const std::vector<double>& x) {
    double sum = 0.0;
    for (double v : x) sum += v * v;
    return std::sqrt(sum / static_cast<double>(x.size()));
}

/// Gaussian noise of `fraction` times the signal's RMS, from a fixed seed.
void add_noise(std::vector<double>& x, double fraction, std::mt19937& random) {
    std::normal_distribution<double> noise(0.0, fraction * rms(x));
    for (double& v : x) v += noise(random);
}

void expect_modes(const ModalFit& fit, double relative, double zeta_absolute, bool heights = true) {
    const auto truth = tank_modes();
    ASSERT_EQ(fit.modes.size(), truth.size());
    for (std::size_t n = 0; n < truth.size(); ++n) {
        SCOPED_TRACE(::testing::Message() << "mode " << n + 1);
        EXPECT_NEAR(fit.modes[n].frequency, truth[n].omega, relative * truth[n].omega);
        EXPECT_NEAR(fit.modes[n].damping_ratio, truth[n].zeta, zeta_absolute);
        EXPECT_NEAR(fit.modes[n].mass, truth[n].mass, relative * truth[n].mass);
        if (heights) {
            EXPECT_NEAR(fit.modes[n].height, truth[n].height, relative * std::abs(truth[n].height));
        }
    }
}

TEST(ModalFit, RecoversRectangularTankModesFromFreeDecay) {
    const ModalRecord record = synthesise(tank_modes(), braking_pulse());
    const ModalFit fit = fit_modes({&record, 1}, theory_frequencies(1.0));

    // noise-free: measured errors are ~1e-13 (RK4 and round-off); 1e-6 is the brief's bound and
    // leaves room for an earlier stop of the optimiser, while a wrong basin misses it by far
    constexpr double relative = 1e-6;
    constexpr double zeta_absolute = 1e-6;
    expect_modes(fit, relative, zeta_absolute);
    EXPECT_LT(fit.force_residual, relative);
    EXPECT_LT(fit.moment_residual, relative);
}

TEST(ModalFit, RecoversFundamentalModeFromNoisyRecord) {
    ModalRecord record = synthesise(tank_modes(), braking_pulse());
    std::mt19937 random(20240611);
    add_noise(record.force, 0.02, random);
    add_noise(record.moment, 0.02, random);
    const ModalFit fit = fit_modes({&record, 1}, theory_frequencies(1.0));
    const TheoryMode truth = tank_modes()[0];

    // the brief's bounds for a particle run's noise; this seed gives omega 2e-5, mass 1.3e-3 and
    // zeta 7e-5 off, while a neighbouring basin would put omega several per cent off
    constexpr double omega_relative = 0.005;
    constexpr double mass_relative = 0.02;
    constexpr double zeta_absolute = 0.005;
    EXPECT_NEAR(fit.modes[0].frequency, truth.omega, omega_relative * truth.omega);
    EXPECT_NEAR(fit.modes[0].mass, truth.mass, mass_relative * truth.mass);
    EXPECT_NEAR(fit.modes[0].damping_ratio, truth.zeta, zeta_absolute);
}

TEST(ModalFit, ConvergesFromInitialFrequenciesTwentyPercentOff) {
    const ModalRecord record = synthesise(tank_modes(), braking_pulse());
    const auto truth = tank_modes();
    for (const auto& [first, second] : {std::pair{0.8, 0.8}, {1.2, 1.2}, {1.2, 0.8}, {0.8, 1.2}}) {
        SCOPED_TRACE(::testing::Message() << "initial frequencies x " << first << ", " << second);
        const std::vector<double> initial = {first * truth[0].omega, second * truth[1].omega};
        const ModalFit fit = fit_modes({&record, 1}, initial);

        // the same minimum as from the theory's values: noise-free tolerances
        constexpr double relative = 1e-6;
        constexpr double zeta_absolute = 1e-6;
        expect_modes(fit, relative, zeta_absolute);
    }
}

TEST(ModalFit, RecoversModesFromSweptSine) {
    const ModalRecord record = synthesise(tank_modes(), swept_sine());
    const ModalFit fit = fit_modes({&record, 1}, theory_frequencies(1.0));

    // noise-free, as the free decay
    constexpr double relative = 1e-6;
    constexpr double zeta_absolute = 1e-6;
    expect_modes(fit, relative, zeta_absolute);
}

TEST(ModalFit, FreeDecayAndSweptSineShareTheModes) {
    const std::vector<ModalRecord> records = {synthesise(tank_modes(), braking_pulse()),
                                              synthesise(tank_modes(), swept_sine())};
    const ModalFit fit = fit_modes(records, theory_frequencies(1.0));

    // noise-free, as the free decay; each record starts from rest on its own
    constexpr double relative = 1e-6;
    constexpr double zeta_absolute = 1e-6;
    expect_modes(fit, relative, zeta_absolute);
    EXPECT_LT(fit.force_residual, relative);
}

TEST(ModalFit, LeavesHeightsUnfittedWithoutMoment) {
    ModalRecord record = synthesise(tank_modes(), braking_pulse());
    record.moment.clear();
    const ModalFit fit = fit_modes({&record, 1}, theory_frequencies(1.0));

    // the force alone gives frequencies, dampings and masses to the noise-free tolerance
    constexpr double relative = 1e-6;
    constexpr double zeta_absolute = 1e-6;
    expect_modes(fit, relative, zeta_absolute, false);
    for (const FittedMode& mode : fit.modes) EXPECT_TRUE(std::isnan(mode.height));
    EXPECT_TRUE(std::isnan(fit.moment_residual));
}

TEST(ModalFit, RejectsMismatchedLengths) {
    const std::vector<double> omega = theory_frequencies(1.0);
    ModalRecord record = synthesise(tank_modes(), braking_pulse());
    record.force.pop_back();
    EXPECT_THROW(fit_modes({&record, 1}, omega), SimulationError);

    record = synthesise(tank_modes(), braking_pulse());
    record.moment.pop_back();
    EXPECT_THROW(fit_modes({&record, 1}, omega), SimulationError);
}

TEST(ModalFit, RejectsNonPositiveSampleInterval) {
    const std::vector<double> omega = theory_frequencies(1.0);
    ModalRecord record = synthesise(tank_modes(), braking_pulse());
    for (double bad : {0.0, -dt}) {
        record.dt = bad;
        EXPECT_THROW(fit_modes({&record, 1}, omega), SimulationError);
    }
}

TEST(ModalFit, RejectsMissingRecordsAndFrequencies) {
    const ModalRecord record = synthesise(tank_modes(), braking_pulse());
    EXPECT_THROW(fit_modes({}, theory_frequencies(1.0)), SimulationError);
    EXPECT_THROW(fit_modes({&record, 1}, {}), SimulationError);
}

}  // namespace
}  // namespace cargodyn::cargo
