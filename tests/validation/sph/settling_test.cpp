// A settled liquid is at rest: released (the damping off, the tank still) it must stay where it
// settled. The lattice fill keeps its sites dx/2 from the walls and the boundary layers lie dx/2
// behind them, so along a curved wall it leaves gaps up to a spacing wide; a strongly damped
// liquid creeps into them so slowly that its kinetic energy stays small, and once released falls
// into them at once (the shipped half-full cylinder at dx = 0.1 m after 3 s at 20 1/s: its
// centre of gravity fell 25 mm and its kinetic energy rose to 120 J within 3 s of the release,
// and its sloshing fit read that fall as damping). `cargo::settle` now also waits for the
// centre of gravity to stop moving (drift_threshold), and the liquid's default damping is 0.5 1/s
// (scenario::default_settling; docs/models/sph.md, "Fill and settling").
// Scene: the shipped cylinder's section (R = 0.9 m, its 48-gon, half full) in a slice 4 dx long
// between free-slip end walls, dx = 0.1 m, the shipped liquid (c0 = 25 m/s).
// Reference: statics, a liquid at rest stays at rest. Tolerances: over 3 s after the release the
// centre of gravity moves less than 0.01 dx (1 mm; measured 0.5 mm, the creep drift_threshold
// lets through) and the kinetic energy stays below 1e-4 m g H (measured 2e-6; the former settle,
// 3 s at 20 1/s: 12.7 mm and 8e-4). The former settle must fail the same check, so the check can
// tell the two apart.
#include "cargodyn/cargo/liquid_cargo.hpp"
#include "support/measured.hpp"
#include "validation/sph/sph_scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace cargodyn {
namespace {

constexpr double radius = 0.9, dx = 0.1, c0 = 25.0;  // [m], [m], [m/s]

cargo::LiquidCargo half_full_slice() {
    const auto tank = geometry::make_cylinder_tank(radius, 4 * dx, 1, 0.0, 48);
    const sph::SphConfig config = test::water(dx, c0);
    cargo::LiquidFillSpec spec;
    spec.fill_fraction = 0.5;
    return cargo::LiquidCargo(tank, cargo::fill_liquid(tank, config, spec), config);
}

struct Release {
    double drop;             ///< the centre of gravity's largest move from its settled place [m]
    double kinetic_energy;   ///< the largest kinetic energy after the release / (m g H) [-]
};

Release release(cargo::LiquidCargo& cargo) {
    const double weight_height =
        particles::total_mass(cargo.particles()) * standard_gravity * 2.0 * radius;
    const Vec3 settled = particles::centre_of_mass(cargo.particles());
    Release r{0.0, 0.0};
    for (double t = 0.05; t <= 3.0 + 1e-9; t += 0.05) {
        cargo.advance(t, test::at_rest);
        r.drop = std::max(r.drop, (particles::centre_of_mass(cargo.particles()) - settled).norm());
        r.kinetic_energy =
            std::max(r.kinetic_energy, particles::kinetic_energy(cargo.particles()) / weight_height);
    }
    return r;
}

TEST(SphSettling, ASettledLiquidStaysAtRestWhenReleased) {
    // the liquid's default settling (scenario::default_settling)
    cargo::LiquidCargo cargo = half_full_slice();
    cargo::SettlingParams params;
    params.damping_rate = 0.5;
    params.min_time = 2.0;
    params.max_time = 20.0;
    params.drift_threshold = 1e-4;
    const cargo::SettlingResult settled = cargo::settle(cargo, params);
    const Release now = release(cargo);

    // the former: 3 s at 20 1/s, stopped by the kinetic energy alone (min_time = max_time)
    cargo::LiquidCargo former = half_full_slice();
    former.advance(3.0, test::at_rest, 20.0);
    former.set_time(0.0);
    const Release before = release(former);

    test::record_measuredf("settled in %.2f s (converged %s); released: centre moved %.2f mm, "
                           "kinetic energy %.1e m g H (the former settle: %.1f mm, %.1e)",
                           settled.time, settled.converged ? "yes" : "no", 1e3 * now.drop,
                           now.kinetic_energy, 1e3 * before.drop, before.kinetic_energy);
    EXPECT_TRUE(settled.converged);
    EXPECT_LT(now.drop, 0.01 * dx);
    EXPECT_LT(now.kinetic_energy, 1e-4);
    EXPECT_GT(before.drop, 0.01 * dx) << "the check does not tell the former settle apart";
}

}  // namespace
}  // namespace cargodyn
