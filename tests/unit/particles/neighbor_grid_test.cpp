// Neighbour search against brute force (the oracle) on random polydisperse configurations.
#include "cargodyn/particles/neighbor_grid.hpp"
#include "cargodyn/particles/particle_set.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace cargodyn::particles {
namespace {

using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

Pairs grid_pairs(const NeighborGrid& g) {
    Pairs out;
    for (std::size_t s = 0; s < g.pair_count(); ++s) out.emplace_back(g.owner()[s], g.partner()[s]);
    std::sort(out.begin(), out.end());
    return out;
}

struct Cloud {
    std::vector<Vec3> x;
    std::vector<double> r;
};

Cloud random_cloud(std::size_t n, double box, std::uint64_t seed, double spill = 0.0) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> pos(-spill, box + spill), rad(0.004, 0.006);
    Cloud c;
    for (std::size_t i = 0; i < n; ++i) {
        c.x.emplace_back(pos(rng), pos(rng), pos(rng));
        c.r.push_back(rad(rng));
    }
    return c;
}

TEST(NeighborGrid, EqualsBruteForceOnRandomConfigurations) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const Cloud c = random_cloud(3000, 0.2, seed);
        NeighborGrid g(Vec3::Zero(), Vec3::Constant(0.2), 0.006, 0.002);
        g.build(c.x, c.r);
        auto expected = brute_force_pairs(c.x, c.r, 0.002);
        std::sort(expected.begin(), expected.end());
        EXPECT_EQ(grid_pairs(g), expected) << "seed " << seed;
        EXPECT_GT(expected.size(), 1000u);
    }
}

// Particles already in cell order (as DemStep builds them) take the half stencil; the pairs must
// be the same
TEST(NeighborGrid, EqualsBruteForceOnParticlesInCellOrder) {
    for (std::uint64_t seed : {4u, 5u}) {
        const Cloud raw = random_cloud(3000, 0.2, seed, 0.02);
        NeighborGrid g(Vec3::Zero(), Vec3::Constant(0.2), 0.006, 0.002);
        Cloud c;
        for (const std::uint32_t i : g.cell_order(raw.x)) {
            c.x.push_back(raw.x[i]);
            c.r.push_back(raw.r[i]);
        }
        ASSERT_EQ(g.cell_order(c.x).front(), 0u);
        g.build(c.x, c.r, NeighborGrid::SlotOrder::gap);
        auto expected = brute_force_pairs(c.x, c.r, 0.002);
        std::sort(expected.begin(), expected.end());
        EXPECT_EQ(grid_pairs(g), expected) << "seed " << seed;
        EXPECT_GT(expected.size(), 1000u);
    }
}

TEST(NeighborGrid, FindsPairsOfParticlesOutsideTheDomain) {
    const Cloud c = random_cloud(1500, 0.1, 7, 0.05);
    NeighborGrid g(Vec3::Zero(), Vec3::Constant(0.1), 0.006, 0.002);
    g.build(c.x, c.r);
    auto expected = brute_force_pairs(c.x, c.r, 0.002);
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(grid_pairs(g), expected);
}

// The transpose lists every pair (i, j), i < j, once under j, each row ascending.
TEST(NeighborGrid, TransposeListsEveryPairOnceUnderItsPartner) {
    const Cloud c = random_cloud(2000, 0.15, 11);
    NeighborGrid g(Vec3::Zero(), Vec3::Constant(0.15), 0.006, 0.002);
    g.build(c.x, c.r);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> transposed;
    for (std::uint32_t j = 0; j < c.x.size(); ++j)
        for (auto k = g.reverse_offsets()[j]; k < g.reverse_offsets()[j + 1]; ++k) {
            const std::uint32_t i = g.reverse_partner()[k];
            EXPECT_LT(i, j);
            if (k > g.reverse_offsets()[j]) {
                EXPECT_LT(g.reverse_partner()[k - 1], i);
            }
            transposed.emplace_back(i, j);
        }
    std::sort(transposed.begin(), transposed.end());
    EXPECT_EQ(transposed, grid_pairs(g));
}

// SlotOrder::gap (the DEM pair loop's order): the same pairs, each row ascending in the surface
// gap at the build (ties by partner), gaps equal to |x_i - x_j| - r_i - r_j, and find_slot()
// finding every pair and nothing else.
TEST(NeighborGrid, GapOrderSortsRowsByTheGap) {
    const Cloud c = random_cloud(2000, 0.15, 13);
    NeighborGrid g(Vec3::Zero(), Vec3::Constant(0.15), 0.006, 0.002);
    g.build(c.x, c.r, NeighborGrid::SlotOrder::gap);
    auto expected = brute_force_pairs(c.x, c.r, 0.002);
    std::sort(expected.begin(), expected.end());
    ASSERT_EQ(grid_pairs(g), expected);
    ASSERT_EQ(g.gap().size(), g.pair_count());
    for (std::uint32_t i = 0; i < c.x.size(); ++i)
        for (auto s = g.offsets()[i]; s < g.offsets()[i + 1]; ++s) {
            const std::uint32_t j = g.partner()[s];
            EXPECT_NEAR(g.gap()[s], (c.x[i] - c.x[j]).norm() - c.r[i] - c.r[j], 1e-15);
            EXPECT_EQ(g.find_slot(i, j), s);
            if (s > g.offsets()[i]) {
                EXPECT_TRUE(g.gap()[s - 1] < g.gap()[s] ||
                            (g.gap()[s - 1] == g.gap()[s] && g.partner()[s - 1] < j));
            }
        }
    EXPECT_TRUE(g.reverse_offsets().empty()) << "no transpose in gap order";
    EXPECT_EQ(g.find_slot(0, 0), g.pair_count()) << "no pair of a particle with itself";
    g.build(c.x, c.r);  // back to partner order: no gaps kept, the transpose built
    EXPECT_TRUE(g.gap().empty());
    EXPECT_EQ(g.reverse_offsets().size(), c.x.size() + 1);
}

TEST(NeighborGrid, RebuildIsNeededOnlyAfterHalfTheSkin) {
    Cloud c = random_cloud(100, 0.1, 5);
    NeighborGrid g(Vec3::Zero(), Vec3::Constant(0.1), 0.006, 0.002);
    g.build(c.x, c.r);
    EXPECT_FALSE(g.needs_rebuild(c.x));
    c.x[42].x() += 0.0009;  // less than skin / 2
    EXPECT_FALSE(g.needs_rebuild(c.x));
    c.x[42].x() += 0.0002;  // now beyond
    EXPECT_TRUE(g.needs_rebuild(c.x));
}

TEST(NeighborGrid, CellOrderIsAPermutation) {
    const Cloud c = random_cloud(500, 0.1, 9);
    NeighborGrid g(Vec3::Zero(), Vec3::Constant(0.1), 0.006, 0.002);
    auto order = g.cell_order(c.x);
    std::sort(order.begin(), order.end());
    for (std::uint32_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i);
}

TEST(NeighborGrid, CellOrderRunsAlongTheLongestExtentOfTheParticlesSlowest) {
    // a shallow bed in a cubic domain: 0.3 m long (x), 0.1 m wide (y), 0.02 m high (z). The
    // order must be x slowest, z fastest whatever the domain's own shape, so the cell index
    // along x never decreases and, within one x cell, the index along y never does.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> ux(0.0, 0.3), uy(0.0, 0.1), uz(0.0, 0.02);
    std::vector<Vec3> x;
    for (int i = 0; i < 2000; ++i) x.emplace_back(ux(rng), uy(rng), uz(rng));
    NeighborGrid g(Vec3::Zero(), Vec3::Constant(0.3), 0.004, 0.002);
    const double h = g.cell_size();
    const auto cell = [&](const Vec3& p, int d) { return static_cast<int>(std::floor(p[d] / h)); };
    const auto order = g.cell_order(x);
    for (std::size_t k = 1; k < order.size(); ++k) {
        const Vec3 &a = x[order[k - 1]], &b = x[order[k]];
        ASSERT_LE(cell(a, 0), cell(b, 0)) << "at " << k;
        if (cell(a, 0) == cell(b, 0)) {
            ASSERT_LE(cell(a, 1), cell(b, 1)) << "at " << k;
        }
    }
}

}  // namespace
}  // namespace cargodyn::particles
