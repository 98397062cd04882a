// Transverse sloshing of a half-full horizontal circular cylinder: free decay of the first mode
// after a small lateral acceleration step, in a quasi-two-dimensional slice of the tank.
// Reference: the Ritz solution for the first antisymmetric mode of a horizontal circular cylinder,
// omega_1^2 R / g = 1.3557 at h/D = 0.5 (Budiansky 1960; McIver 1989, J. Fluid Mech. 201:243;
// the table of cargo::circular_cylinder_transverse_mode, interpolated at the fill's own h/D).
// Measured: the frequency and damping ratio of one mode fitted by cargo::fit_modes (variable
// projection) to the sloshing part of the lateral wall force, F_y + m a_y.
// Scene: R = 0.2 m at dx = 1 cm (20 spacings per radius, as in issue 17's check), a slice 4 dx
// long between free-slip end walls, the shipped cylinder's 48-gon of the circle's area, the
// shipped liquid (free-slip walls, alpha = 0.01, delta = 0.02), c0 = 10 m/s (25x the slosh
// speeds); a ramp of 0.2 s to 0.3 m/s^2 (a surface tilt of 1.7 deg, 0.6 dx at the wall) held
// for four periods, after 0.5 s of settling.
// Tolerances: frequency 2 %, issue 17's criterion for sloshing against linear theory. Damping
// ratio below 0.035, half the 0.05-0.07 of issue 17's check: water in such a tank damps at below
// 0.001 (laminar boundary layers), so all of it is numerical. Measured: +0.9 % and 0.027. On a
// 64-gon, with the boundary particles left on the lattice's staircase instead of smooth layers
// the same liquid gave +3.6 % and 0.047, and the former no-slip walls with alpha = 0.02 and
// delta = 0.1 +2.9 % and 0.088: both fail. The shipped cube, with flat walls, damps at below
// 0.01 (docs/results.md, "Sloshing: frequency and damping").
#include "cargodyn/cargo/modal_fit.hpp"
#include "cargodyn/cargo/sloshing_theory.hpp"
#include "support/measured.hpp"
#include "validation/sph/sph_scene.hpp"

#include <gtest/gtest.h>

#include <array>
#include <numbers>

namespace cargodyn {
namespace {

struct CylinderDecay {
    double frequency_ratio;  ///< fitted omega / Ritz omega [-]
    double damping_ratio;    ///< fitted zeta [-]
};

CylinderDecay cylinder_decay() {
    constexpr double radius = 0.2, dx = 0.01, c0 = 10.0;
    constexpr int segments = 48;  // the shipped cylinder's
    const double length = 4 * dx;
    const auto tank = geometry::make_cylinder_tank(radius, length, 1, 0.0, segments);
    const sph::SphConfig config = test::water(dx, c0);
    cargo::LiquidFillSpec spec;
    spec.fill_fraction = 0.5;
    cargo::LiquidCargo cargo(tank, cargo::fill_liquid(tank, config, spec), config);

    // the lattice fill's transient removed with boosted damping, then the clock reset
    constexpr double settle_time = 0.5, settle_damping = 20.0;  // [s], [1/s]
    cargo.advance(settle_time, test::at_rest, settle_damping);
    cargo.set_time(0.0);

    // theory at the fill's own h/D: its area fraction from the particle count
    const double mass = cargo.particles().size() * config.particle_mass();
    const double fill = mass / (config.density * std::numbers::pi * radius * radius * length);
    const double depth = cargo::circular_fill_depth(radius, fill);
    const auto theory =
        cargo::circular_cylinder_transverse_mode(radius, depth, mass, standard_gravity);

    // ramp to a_y and hold; the sloshing force is sampled as the mean over each 5 ms
    constexpr double ramp = 0.2, acceleration = 0.3, sample = 0.005;  // [s], [m/s^2], [s]
    const auto motion = [&](double t) {
        TankMotion m;
        const double s = std::min(1.0, t / ramp);
        m.acceleration.y() = acceleration * s * s * (3.0 - 2.0 * s);
        return m;
    };
    const double period = 2.0 * std::numbers::pi / theory.frequency;
    cargo::ModalRecord record;
    record.dt = sample;
    for (double t = sample; t < ramp + 4.0 * period; t += sample) {
        const double force = cargo.advance(t, motion).force.y();
        const double a = motion(t - 0.5 * sample).acceleration.y();
        record.acceleration.push_back(a);
        record.force.push_back(force + mass * a);
    }
    const std::array<cargo::ModalRecord, 1> records{record};
    const std::array<double, 1> initial{theory.frequency};
    const cargo::ModalFit fit = cargo::fit_modes(records, initial);
    return {fit.modes[0].frequency / theory.frequency, fit.modes[0].damping_ratio};
}

TEST(SphCylinderSloshing, TransverseModeWithinTwoPercentOfRitzAndLightlyDamped) {
    constexpr double frequency_tolerance = 0.02, damping_limit = 0.035;
    const CylinderDecay r = cylinder_decay();
    test::record_measuredf("f / f_Ritz = %.4f, zeta = %.4f", r.frequency_ratio, r.damping_ratio);
    EXPECT_NEAR(r.frequency_ratio, 1.0, frequency_tolerance);
    EXPECT_LT(r.damping_ratio, damping_limit);
}

}  // namespace
}  // namespace cargodyn
