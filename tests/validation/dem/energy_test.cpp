// Zero damping (e = 1) and zero friction: velocity Verlet keeps the total energy (kinetic plus
// elastic) bounded. Reference: symplectic integrator, energy error O(dt^2) without drift.
// Tolerance: drift below 0.1 % over 1e5 steps (issue 2).
#include "support/dem_scene.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>

#include <random>

namespace cargodyn {
namespace {

double elastic_energy(const cargo::ParticleCargo& cargo, double kn) {
    const auto& p = cargo.particles();
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            const double overlap = p.radius[i] + p.radius[j] - (p.x[i] - p.x[j]).norm();
            if (overlap > 0) e += 0.5 * kn * overlap * overlap;
        }
    const geometry::MeshContactGrid walls(cargo.tank(), 0.01);
    for (std::size_t i = 0; i < p.size(); ++i) {
        geometry::WallContact c[8];
        const int n = walls.find_contacts(p.x[i], p.radius[i], c, 8);
        for (int k = 0; k < n; ++k)
            if (c[k].overlap > 0) e += 0.5 * kn * c[k].overlap * c[k].overlap;
    }
    return e;
}

TEST(Energy, NoDriftWithoutDampingAndFriction) {
    const double kn = 1e5, r = 0.005;
    const dem::Material m = test::linear_material(1.0, 0.0, kn);
    particles::ParticleSet set;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) {
                set.add(Vec3(-0.03 + 0.02 * i, -0.03 + 0.02 * j, -0.03 + 0.02 * k), r, m.density);
                set.v.back() = Vec3(u(rng), u(rng), u(rng));
            }
    auto config = test::config_for(m, "linear_spring_dashpot");
    const double dt = dem::stable_time_step(config, r, 0.02);
    auto cargo = test::make_box_cargo(Vec3(0.1, 0.1, 0.1), std::move(set), config, dt);
    cargo.advance(0.0, test::at_rest);
    const double e0 = particles::kinetic_energy(cargo.particles()) + elastic_energy(cargo, kn);
    double worst = 0.0;
    for (int block = 0; block < 100; ++block) {
        cargo.advance(cargo.time() + 1000 * dt, test::at_rest);
        const double e = particles::kinetic_energy(cargo.particles()) + elastic_energy(cargo, kn);
        worst = std::max(worst, std::abs(e - e0) / e0);
    }
    test::record_measuredf("largest relative error %.2g over %zu steps (%zu list rebuilds)", worst,
                           cargo.steps_taken(), cargo.dem().neighbors().build_count());
    EXPECT_GE(cargo.steps_taken(), 100000u);
    EXPECT_LT(worst, 1e-3);
    EXPECT_GT(cargo.dem().neighbors().build_count(), 10u) << "the list was rebuilt many times";
}

}  // namespace
}  // namespace cargodyn
