#include "cargodyn/particles/particle_set.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <new>

namespace cargodyn::particles {
namespace {

// Adding a field to ParticleSet changes its size: then add it to permute() and to this test.
static_assert(sizeof(ParticleSet) == 11 * sizeof(std::vector<double>),
              "ParticleSet gained or lost a field: update permute() and this test");

TEST(ParticleSet, PermuteMovesEveryField) {
    ParticleSet s;
    for (int i = 0; i < 5; ++i) {
        s.add(Vec3(i, 0, 0), 0.001 * (i + 1), 1000.0 + i, static_cast<std::uint16_t>(i));
        s.v[i] = Vec3(0, i, 0);
        s.omega[i] = Vec3(0, 0, i);
        s.force[i] = Vec3(i, i, 0);
        s.torque[i] = Vec3(0, i, i);
        s.wall_history[i].count = static_cast<std::uint8_t>(i);
        s.wall_history[i].feature[0] = i;
    }
    const std::vector<std::uint32_t> order{3, 0, 4, 1, 2};
    ParticleSet p = s;
    permute(p, order);
    for (std::size_t k = 0; k < order.size(); ++k) {
        const auto i = order[k];
        EXPECT_EQ(p.x[k], s.x[i]);
        EXPECT_EQ(p.v[k], s.v[i]);
        EXPECT_EQ(p.omega[k], s.omega[i]);
        EXPECT_EQ(p.force[k], s.force[i]);
        EXPECT_EQ(p.torque[k], s.torque[i]);
        EXPECT_EQ(p.radius[k], s.radius[i]);
        EXPECT_EQ(p.mass[k], s.mass[i]);
        EXPECT_EQ(p.inertia[k], s.inertia[i]);
        EXPECT_EQ(p.material[k], s.material[i]);
        EXPECT_EQ(p.id[k], s.id[i]);
        EXPECT_EQ(p.wall_history[k].count, s.wall_history[i].count);
        EXPECT_EQ(p.wall_history[k].feature[0], s.wall_history[i].feature[0]);
    }
}

TEST(ParticleSet, SphereMassAndInertia) {
    ParticleSet s;
    s.add(Vec3::Zero(), 0.01, 2500.0);
    const double m = 2500.0 * 4.0 / 3.0 * 3.14159265358979323846 * 1e-6;
    EXPECT_NEAR(s.mass[0], m, 1e-15);
    EXPECT_NEAR(s.inertia[0], 0.4 * m * 1e-4, 1e-18);
    EXPECT_NEAR(total_mass(s), m, 1e-15);
}

TEST(ParticleSet, InertiaTensorOfTwoSpheresIsParallelAxis) {
    ParticleSet s;
    s.add(Vec3(-1, 0, 0), 0.1, 1000.0);
    s.add(Vec3(1, 0, 0), 0.1, 1000.0);
    const Mat3 j = inertia_tensor(s, Vec3::Zero());
    const double m = s.mass[0], i0 = s.inertia[0];
    EXPECT_NEAR(j(0, 0), 2 * i0, 1e-12);
    EXPECT_NEAR(j(1, 1), 2 * (i0 + m), 1e-12);
    EXPECT_NEAR(j(2, 2), 2 * (i0 + m), 1e-12);
    EXPECT_NEAR(j(0, 1), 0.0, 1e-12);
}

}  // namespace
}  // namespace cargodyn::particles

namespace cargodyn::particles {
namespace {

// Eigen leaves a default-constructed Vec3 uninitialised; a wall history's unused slots are
// written into checkpoints, so they must be zero (else two identical runs give different files).
// Placement new over a buffer of 0xff bytes: an uninitialised slot would read back as NaN.
TEST(WallHistory, StartsWithEverySpringSlotZero) {
    alignas(WallHistory) unsigned char buffer[sizeof(WallHistory)];
    std::memset(buffer, 0xff, sizeof(buffer));
    const WallHistory* h = new (buffer) WallHistory;
    EXPECT_EQ(h->count, 0);
    for (const Vec3& s : h->spring) EXPECT_EQ(s, Vec3::Zero());
}

}  // namespace
}  // namespace cargodyn::particles
