// SphStep: conservation by the pair terms; boundary sampling; configuration checks.
// References: antisymmetric central pair forces conserve linear and angular momentum exactly
// (Monaghan 1992, section 2.4), so a free blob keeps both to round-off (1e-12 relative); with
// either integrator (Verlet, predictor-corrector) without dissipation (alpha = delta = 0)
// conserves energy to second order: halving dt divides the drift by about four (tolerance: a
// ratio of at least 3).
#include "cargodyn/sph/sph_step.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/tank_builders.hpp"

#include <gtest/gtest.h>

#include <random>

namespace cargodyn::sph {
namespace {

/// A cube of 6^3 particles with random velocities in the middle of a large box, no gravity;
/// penalty walls (no boundary particles to sample for a box this large).
struct Blob {
    geometry::TriangleMesh tank = geometry::make_box_tank(1.0, 1.0, 1.0, 1, 0.0);
    SphConfig config;
    particles::ParticleSet set;
    FluidState fluid;

    explicit Blob(double alpha = 0.02, double delta = 0.1, const char* wall = "penalty") {
        config.spacing = 0.01;
        config.speed_of_sound = 10.0;
        config.artificial_viscosity = alpha;
        config.density_diffusion = delta;
        config.wall = wall;
        std::mt19937_64 rng(3);
        std::uniform_real_distribution<double> u(-0.2, 0.2);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
                for (int k = 0; k < 6; ++k) {
                    set.add(0.01 * Vec3(i, j, k), 0.01, 1000.0);
                    set.mass.back() = config.particle_mass();
                    set.v.back() = Vec3(u(rng), u(rng), u(rng));
                    fluid.density.push_back(1000.0 * (1.0 + 0.002 * u(rng)));
                }
    }
};

Vec3 momentum(const particles::ParticleSet& s) {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < s.size(); ++i) p += s.mass[i] * s.v[i];
    return p;
}

Vec3 angular_momentum(const particles::ParticleSet& s) {
    Vec3 l = Vec3::Zero();
    for (std::size_t i = 0; i < s.size(); ++i) l += s.mass[i] * s.x[i].cross(s.v[i]);
    return l;
}

void run(Blob& b, SphStep& step, int steps, double dt) {
    const FrameLoads none;
    step.prime(b.set, b.fluid, none);
    for (int k = 0; k < steps; ++k) step.step(b.set, b.fluid, none, none, dt);
}

// The fast pair loop (each particle's full row from the half list and its transpose) against
// the formulas of sph.md, eqs. 3-9, summed over every pair by brute force: the same rates to
// round-off (1e-12 of the largest, about 1e4 ulp of headroom for the different summation
// order), with every term switched on (artificial and laminar viscosity, delta-SPH with its
// hydrostatic part, gravity) and two regions that must not interact.
TEST(SphStep, RatesEqualABruteForceSumOverAllPairs) {
    constexpr double tolerance = 1e-12;
    Blob b;
    b.config.kinematic_viscosity = 1e-3;
    for (std::size_t i = 0; i < b.set.size(); ++i) b.set.material[i] = b.set.x[i].x() > 0.025;
    FrameLoads loads;
    loads.gravity_tank = Vec3(0.0, 0.0, -9.81);
    SphStep step(b.config, b.tank);
    step.prime(b.set, b.fluid, loads);

    const auto& k = std::get<WendlandC2>(step.kernel());
    const TaitEquation& eos = step.equation_of_state();
    const double h = k.smoothing_length, c0 = eos.speed_of_sound, eta2 = 0.01 * h * h;
    const double alpha = b.config.artificial_viscosity, nu = b.config.kinematic_viscosity;
    const Vec3 hydrostatic = eos.reference_density * loads.gravity_tank / (c0 * c0);
    const auto& x = b.set.x;
    const auto& v = b.set.v;
    const auto& rho = b.fluid.density;
    double acc_scale = 0.0, rate_scale = 0.0, acc_error = 0.0, rate_error = 0.0;
    for (std::size_t i = 0; i < b.set.size(); ++i) {
        Vec3 a = loads.gravity_tank;
        double d = 0.0;
        for (std::size_t j = 0; j < b.set.size(); ++j) {
            const Vec3 r = x[i] - x[j];
            if (j == i || r.norm() >= k.support_radius || b.set.material[i] != b.set.material[j])
                continue;
            const Vec3 grad = k.gradient(r), vij = v[i] - v[j];
            const double r2 = r.squaredNorm(), mu = h * vij.dot(r) / (r2 + eta2);
            const double viscosity =
                vij.dot(r) < 0.0 ? -alpha * c0 * mu / (0.5 * (rho[i] + rho[j])) : 0.0;
            const double pi = eos.pressure(rho[i]), pj = eos.pressure(rho[j]);
            a -= b.set.mass[j] * (pi / (rho[i] * rho[i]) + pj / (rho[j] * rho[j]) + viscosity) * grad;
            a += b.set.mass[j] * 4.0 * nu * r.dot(grad) / ((rho[i] + rho[j]) * (r2 + eta2)) * vij;
            const double psi = 2.0 * b.config.density_diffusion * h * c0 *
                               (rho[j] - rho[i] + hydrostatic.dot(r)) * grad.dot(r) / r2;
            d += b.set.mass[j] * vij.dot(grad) - b.set.mass[j] / rho[j] * psi;
        }
        acc_scale = std::max(acc_scale, a.norm());
        rate_scale = std::max(rate_scale, std::abs(d));
        acc_error = std::max(acc_error, (step.acceleration()[i] - a).norm());
        rate_error = std::max(rate_error, std::abs(step.density_rate()[i] - d));
    }
    ASSERT_GT(acc_scale, 1.0);
    ASSERT_GT(rate_scale, 1.0);
    EXPECT_LT(acc_error, tolerance * acc_scale);
    EXPECT_LT(rate_error, tolerance * rate_scale);
}

class SphIntegrator : public ::testing::TestWithParam<const char*> {};

TEST_P(SphIntegrator, FreeBlobConservesMomentumAndAngularMomentum) {
    constexpr double tolerance = 1e-12;
    Blob b;
    b.config.integrator = GetParam();
    const double scale = particles::total_mass(b.set) * 0.2;  // [kg m/s]
    const Vec3 p0 = momentum(b.set), l0 = angular_momentum(b.set);
    SphStep step(b.config, b.tank);
    run(b, step, 200, 2e-4);
    EXPECT_LT((momentum(b.set) - p0).norm(), tolerance * scale);
    EXPECT_LT((angular_momentum(b.set) - l0).norm(), tolerance * scale * 0.1);
    EXPECT_EQ(step.wall_wrench().force, Vec3::Zero());  // far from every wall
}

TEST_P(SphIntegrator, EnergyDriftIsSecondOrderWithoutDissipation) {
    constexpr double minimum_ratio = 3.0;
    double drift[2];
    for (int refine = 0; refine < 2; ++refine) {
        Blob b(0.0, 0.0);
        b.config.integrator = GetParam();
        SphStep step(b.config, b.tank);
        const double e0 = fluid_energy(b.set, b.fluid, step.equation_of_state());
        const double dt = 4e-4 / (1 << refine);
        run(b, step, 100 << refine, dt);
        drift[refine] = std::abs(fluid_energy(b.set, b.fluid, step.equation_of_state()) - e0);
    }
    EXPECT_GT(drift[0], 0.0);
    EXPECT_GT(drift[0] / drift[1], minimum_ratio) << drift[0] << " " << drift[1];
}

INSTANTIATE_TEST_SUITE_P(Sph, SphIntegrator, ::testing::Values("verlet", "predictor_corrector"),
                         [](const auto& info) { return std::string(info.param); });

TEST(BoundaryParticles, ThreeLayersBehindEveryWallOfABox) {
    const double dx = 0.01;
    const auto tank = geometry::make_box_tank(0.1, 0.05, 0.08, 1, 0.0);
    const auto b = sample_boundary(tank, dx, 3 * dx);
    // sites dx/2, 3dx/2, 5dx/2 behind each wall, edges and corners within 3 dx of the surface
    int expected = 0;
    for (int i = -3; i < 13; ++i)
        for (int j = -3; j < 8; ++j)
            for (int k = -3; k < 11; ++k) {
                const auto out = [](int n, int count) {
                    return n < 0 ? -n - 0.5 : (n >= count ? n - count + 0.5 : 0.0);
                };
                const double d = std::sqrt(std::pow(out(i, 10), 2) + std::pow(out(j, 5), 2) +
                                           std::pow(out(k, 8), 2));
                if (d > 0.0 && d < 3.0) ++expected;
            }
    EXPECT_EQ(static_cast<int>(b.size()), expected);
    for (const Vec3& p : b.x)
        EXPECT_FALSE((p.cwiseAbs().array() < Vec3(0.05, 0.025, 0.04).array()).all());
}

/// Wall force on the tank of three layers of liquid at rest density x 1.001 (a uniform pressure)
/// sliding along x at 0.1 m/s over the floor of a box, at the given wall viscosity share.
Vec3 sliding_layer_wall_force(double wall_share) {
    const double dx = 0.01;
    const auto tank = geometry::make_box_tank(0.1, 0.05, 0.08, 1, 0.0);
    SphConfig c;
    c.spacing = dx;
    c.speed_of_sound = 10.0;
    std::get<BoundaryParticles::Parameters>(c.wall_parameters).wall_viscosity_factor = wall_share;
    particles::ParticleSet set;
    FluidState fluid;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 5; ++j)
            for (int k = 0; k < 3; ++k) {
                set.add(Vec3(-0.045 + i * dx, -0.02 + j * dx, -0.035 + k * dx), dx, 1000.0);
                set.mass.back() = c.particle_mass();
                set.v.back() = Vec3(0.1, 0.0, 0.0);
                fluid.density.push_back(1001.0);
            }
    SphStep step(c, tank);
    step.prime(set, fluid, FrameLoads{});
    return step.wall_wrench().force;
}

// The free-slip wall (eq. W7, share 0) passes pressure only, normal to the wall: by the layer's
// mirror symmetry in x its wall force along x vanishes to round-off (1e-9 of the normal force).
// The no-slip wall (share 1) drags the wall along with the liquid: at least 1e-3 of the normal
// force (measured: 0.028), so the share is not ignored.
TEST(BoundaryParticles, FreeSlipWallTakesNoTangentialForceAndNoSlipWallDoes) {
    const Vec3 free_slip = sliding_layer_wall_force(0.0);
    const Vec3 no_slip = sliding_layer_wall_force(1.0);
    ASSERT_GT(std::abs(free_slip.z()), 0.0);
    EXPECT_LT(std::abs(free_slip.x()), 1e-9 * std::abs(free_slip.z()));
    EXPECT_GT(no_slip.x(), 1e-3 * std::abs(no_slip.z()));
}

TEST(SphConfig, RejectsOutOfRangeValues) {
    SphConfig c;
    c.speed_of_sound = 0.0;
    EXPECT_THROW(c.validate(), SimulationError);
    c = SphConfig{};
    c.wall = "ghost";
    EXPECT_THROW(c.validate(), SimulationError);
    c = SphConfig{};
    c.kernel = "gaussian";
    EXPECT_THROW(SphStep(c, geometry::make_box_tank(1, 1, 1, 1, 0)), SimulationError);
}

}  // namespace
}  // namespace cargodyn::sph
