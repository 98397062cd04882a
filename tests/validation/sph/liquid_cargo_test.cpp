// LiquidCargo and the SPH step inside it: thread independence, the hydrostatic balance of the
// density diffusion on the fill, and the adaptive step landing on the interval end.
// References: the fixed-order gathers make a run bit-identical for 1 and 2 threads (Box2D's
// determinism test); the diffusion term with the hydrostatic correction (Fourtakas et al. 2019,
// Comput. Fluids 190:346) vanishes on the hydrostatic fill: the correction is linear in depth and
// the Tait fill density is not, which leaves a rate of about delta h c0 (gamma - 1) rho0 g^2 / c0^4
// (measured 5e-6 of the continuity scale rho0 c0 / h at c0 = 10 m/s, falling as c0^-4); at
// c0 = 200 m/s that is below 1e-10 of the scale, and the tolerance is 1e-9 of it. Without the
// correction the rate at the floor and the surface is 2 delta h rho0 g / c0 / h, 7e-7 of the
// scale, so the test fails without it. advance() lands on t_end exactly (bitwise equality).
#include "cargodyn/cargo/liquid_cargo.hpp"
#include "cargodyn/geometry/tank_builders.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

namespace cargodyn::sph {
namespace {

TEST(SphStep, SameBitsForOneAndTwoThreads) {
    const auto tank = geometry::make_box_tank(0.2, 0.04, 0.2, 1, 0.0);
    SphConfig c;
    c.spacing = 0.01;
    c.speed_of_sound = 10.0;
    cargo::LiquidFillSpec spec;
    spec.depth = 0.08;
    std::vector<Vec3> x[2];
    Wrench w[2];
    const int before = omp_get_max_threads();
    for (int t = 0; t < 2; ++t) {
        omp_set_num_threads(t + 1);
        cargo::LiquidCargo cargo(tank, cargo::fill_liquid(tank, c, spec), c);
        const auto push = [](double) {
            TankMotion m;
            m.acceleration = Vec3(2.0, 0.0, 0.0);
            return m;
        };
        w[t] = cargo.advance(0.05, push);
        x[t] = cargo.particles().x;
    }
    omp_set_num_threads(before);
    EXPECT_EQ(x[0], x[1]);
    EXPECT_EQ(w[0].force, w[1].force);
    EXPECT_EQ(w[0].torque, w[1].torque);
    const bool same = x[0] == x[1] && w[0].force == w[1].force && w[0].torque == w[1].torque;
    test::record_measured(same ? "identical" : "different bits");
}

TEST(SphStep, DensityDiffusionVanishesOnTheHydrostaticFill) {
    const auto tank = geometry::make_box_tank(0.1, 0.1, 0.2, 1, 0.0);
    SphConfig c;
    c.spacing = 0.01;
    cargo::LiquidFillSpec spec;
    spec.depth = 0.1;
    c.speed_of_sound = 200.0;  // [m/s]: the Tait curvature out of the way (see the top)
    auto fill = cargo::fill_liquid(tank, c, spec);
    SphStep step(c, tank);
    FrameLoads loads;
    loads.gravity_tank = Vec3(0.0, 0.0, -standard_gravity);
    step.prime(fill.particles, fill.fluid, loads);
    const double scale = c.density * c.speed_of_sound / c.smoothing_length();
    // at rest the continuity term is zero, so the density rate is the diffusion alone
    double largest = 0.0;
    for (double d : step.density_rate()) {
        EXPECT_NEAR(d, 0.0, 1e-9 * scale);
        largest = std::max(largest, std::abs(d));
    }
    test::record_measuredf("largest rate %.2g of ρ₀ c₀ / h", largest / scale);
}

// An advance ends exactly on the interval end without a sliver step: with the stable step dt, a
// span of 3.001 dt stepped naively would end with a step of 0.001 dt, which costs a whole force
// evaluation and, at the end of an exchange interval, weighs its wrench by almost nothing. The
// last step must be at least a quarter of dt (the advance halves the last two instead).
TEST(SphStep, AdvanceLandsOnTheIntervalEndWithoutASliverStep) {
    const auto tank = geometry::make_box_tank(0.1, 0.04, 0.1, 1, 0.0);
    SphConfig c;
    c.spacing = 0.01;
    cargo::LiquidFillSpec spec;
    spec.depth = 0.05;
    cargo::LiquidCargo cargo(tank, cargo::fill_liquid(tank, c, spec), c);
    const auto rest = [](double) { return TankMotion{}; };
    cargo.advance(0.0, rest);  // primes the forces, so the stable step is the one used next
    const double dt = cargo.sph().stable_time_step();
    const double end = 3.001 * dt;
    const double naive_last = end - std::floor(end / dt) * dt;
    ASSERT_LT(naive_last, 0.25 * dt) << "the span must leave a sliver to a naive stepper";
    cargo.advance(end, rest);
    EXPECT_EQ(cargo.time(), end);
    EXPECT_GE(cargo.last_time_step(), 0.25 * dt);
    EXPECT_LE(cargo.last_time_step(), dt);
    test::record_measuredf("last step %.3f of the stable step (naive: %.4f)",
                           cargo.last_time_step() / dt, naive_last / dt);
    cargo.advance(end + 0.1 * dt, rest);  // a span shorter than one step is one step
    EXPECT_EQ(cargo.time(), end + 0.1 * dt);
}

}  // namespace
}  // namespace cargodyn::sph
