// Linear sloshing in a rectangular tank (length L along x, still depth h) excited by a short
// lateral acceleration pulse, for two depths.
// Reference: linear potential theory, omega_1^2 = g k tanh(k h), k = pi / L (Ibrahim 2005;
// Abramson 1966; validation-data.md 2a); after the pulse the lateral force of the liquid on the
// tank oscillates at the first mode. Measured: the mean period between the zero crossings of the
// lateral wall force over two periods of the free oscillation. Tolerance from issue 5: 3 %. The
// tank is quasi-two-dimensional (4 dx across), where only the modes along x are excited:
// L = 0.4 m at dx = 2 cm (20 particles along), depths 0.1 m (kh = 0.79, 400 particles) and
// 0.2 m (kh = 1.57, 800 particles), boundary-particle walls, c0 = 10 m/s. Measured here: +0.2 %
// and -1.6 %; at dx = 1 cm the shallow case gives +0.4 % (the error is not the resolution's).
#include "support/measured.hpp"
#include "validation/sph/sph_scene.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace cargodyn {
namespace {

struct SloshResult {
    double frequency;  ///< measured [Hz]
    double theory;     ///< sqrt(g k tanh(k h)) / (2 pi) [Hz]
};

/// `periods` of free oscillation are sampled after the pulse.
SloshResult slosh(double length, double depth, double dx, double periods) {
    constexpr double c0 = 10.0;  // [m/s], 10x the slosh speeds here
    const Vec3 size(length, 4 * dx, 2.0 * depth);
    auto cargo = test::box_of_liquid(size, depth, test::water(dx, c0));
    const double k = std::numbers::pi / length;
    const double omega = std::sqrt(standard_gravity * k * std::tanh(k * depth));
    const double period = 2.0 * std::numbers::pi / omega;

    // pulse a sin^2(pi t / tau) along x over a quarter period: a smooth push of the first mode
    const double tau = 0.25 * period, amplitude = 0.3;  // [s], [m/s^2]
    const auto pulse = [&](double t) {
        TankMotion m;
        if (t < tau) m.acceleration.x() = amplitude * std::pow(std::sin(std::numbers::pi * t / tau), 2);
        return m;
    };
    cargo.advance(tau, pulse);

    // lateral force every 5 ms; zero crossings of the free oscillation by linear interpolation
    constexpr double sample = 0.005;
    std::vector<double> t, f;
    for (double time = tau + sample; time < tau + periods * period; time += sample) {
        t.push_back(time);
        f.push_back(cargo.advance(time, pulse).force.x());
    }
    double mean = 0.0;
    for (double v : f) mean += v / f.size();
    std::vector<double> crossings;
    for (std::size_t i = 1; i < f.size(); ++i) {
        const double a = f[i - 1] - mean, b = f[i] - mean;
        if ((a < 0.0) != (b < 0.0)) crossings.push_back(t[i - 1] + sample * a / (a - b));
    }
    EXPECT_GE(crossings.size(), 4u);
    const double half_periods = static_cast<double>(crossings.size() - 1);
    const double measured = 0.5 * half_periods / (crossings.back() - crossings.front());
    return {measured, omega / (2.0 * std::numbers::pi)};
}

TEST(SphSloshing, ShallowFirstModeFrequencyWithinThreePercent) {
    constexpr double tolerance = 0.03;
    const auto r = slosh(0.4, 0.1, 0.02, 2.0);
    test::record_measuredf("f / f_theory = %.4f", r.frequency / r.theory);
    EXPECT_NEAR(r.frequency, r.theory, tolerance * r.theory);
}

TEST(SphSloshing, DeepFirstModeFrequencyWithinThreePercent) {
    constexpr double tolerance = 0.03;
    const auto r = slosh(0.4, 0.2, 0.02, 2.0);
    test::record_measuredf("f / f_theory = %.4f", r.frequency / r.theory);
    EXPECT_NEAR(r.frequency, r.theory, tolerance * r.theory);
}

}  // namespace
}  // namespace cargodyn
