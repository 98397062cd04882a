// The batched law (pair_batch.hpp) in each instruction set this processor has against the scalar
// law as DemStep's scalar pair loop evaluates it (Law::evaluate and tangential_force on Eigen
// vectors): the same bits in every output, for both laws, one material and a pair table of two,
// with springs at rest, sticking and slipping. Tolerance: none — every lane does the scalar
// operations in their order without fused multiply-add.
#include "cargodyn/dem/contact_law.hpp"
#include "cargodyn/dem/pair_batch.hpp"
#include "cargodyn/dem/tangential_spring.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <bit>
#include <cstdint>
#include <numbers>
#include <random>

namespace cargodyn::dem {
namespace {

constexpr double dt = 2e-6;

/// Random touching pairs: overlaps up to 5 % of the radii, velocities and spins of a sloshing
/// bed, springs zero, small (stick) or large (slip).
PairBatch random_batch(std::uint64_t seed, int materials) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    PairBatch b;
    b.size = PairBatch::capacity;
    for (int e = 0; e < b.size; ++e) {
        const double ri = 0.003 + 0.003 * unit(rng), rj = 0.003 + 0.003 * unit(rng);
        const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
        const Vec3 d = (ri + rj) * (1.0 - 0.05 * unit(rng)) * n;
        b.dx[e] = d.x(), b.dy[e] = d.y(), b.dz[e] = d.z();
        b.dist2[e] = d.squaredNorm();
        b.ri[e] = ri, b.rj[e] = rj;
        b.mi[e] = 2500.0 * 4.0 / 3.0 * std::numbers::pi * ri * ri * ri;
        b.mj[e] = 2500.0 * 4.0 / 3.0 * std::numbers::pi * rj * rj * rj;
        b.vx[e] = 0.5 * u(rng), b.vy[e] = 0.5 * u(rng), b.vz[e] = 0.5 * u(rng);
        b.wx[e] = 0.2 * u(rng), b.wy[e] = 0.2 * u(rng), b.wz[e] = 0.2 * u(rng);
        const double spring = e % 3 == 0 ? 0.0 : e % 3 == 1 ? 1e-7 : 1e-3;
        b.sx[e] = spring * u(rng), b.sy[e] = spring * u(rng), b.sz[e] = spring * u(rng);
        b.pair_index[e] = static_cast<std::uint32_t>((e % materials) * (materials + 1) +
                                                     (e / 7) % materials);
    }
    return b;
}

struct Expected {
    Vec3 force, arm, spring;
    double friction_load, overlap;
    bool slip;
};

template <class Law>
Expected scalar_law(const PairBatch& b, int e, const typename Law::Pair& p) {
    // as the reference step's scalar pair loop (ReferenceStep::scalar_pair_forces)
    const Vec3 d(b.dx[e], b.dy[e], b.dz[e]);
    const double range = b.ri[e] + b.rj[e];
    const double dist = std::sqrt(b.dist2[e]);
    const Vec3 normal = d / dist;
    const double overlap = range - dist;
    const double r_eff = b.ri[e] * b.rj[e] / range;
    const double m_eff = b.mi[e] * b.mj[e] / (b.mi[e] + b.mj[e]);
    const Vec3 v_rel = Vec3(b.vx[e], b.vy[e], b.vz[e]) -
                       Vec3(b.wx[e], b.wy[e], b.wz[e]).cross(normal);
    const double vn = v_rel.dot(normal);
    const Vec3 vt = v_rel - vn * normal;
    const auto law =
        Law::evaluate(p, NormalContact{overlap, dist, b.ri[e], b.rj[e], r_eff, m_eff, vn});
    Vec3 spring(b.sx[e], b.sy[e], b.sz[e]);
    const Vec3 ft = tangential_force(spring, normal, vt, law.kt, law.ct, p.mu, law.friction_load, dt);
    const double cap = p.mu * std::abs(law.friction_load);
    const bool slip = std::abs(ft.norm() - cap) <= 1e-9 * cap;  // the force sits on the cap
    return {law.normal_force * normal + ft, -normal.cross(ft), spring, law.friction_load, overlap,
            slip};
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

void expect_bits(double got, double want, const char* what, int e) {
    EXPECT_EQ(bits(got), bits(want)) << what << " of entry " << e << ": " << got << " vs " << want;
}

template <class Law>
void check_every_level(int materials) {
    std::vector<Material> m(materials);
    for (int k = 0; k < materials; ++k) {
        m[k].parameters<HertzMindlin>().young_modulus = 5e6 * (1 + 3 * k);
        m[k].parameters<HertzSjkr>().young_modulus = 5e6 * (1 + 3 * k);
        m[k].parameters<HertzSjkr>().cohesion_energy_density = 2e5 * (1 + k);
        m[k].parameters<LinearSpringDashpot>().normal_stiffness = 2e4 * (1 + k);
        m[k].restitution = 0.5 + 0.3 * k;
        m[k].friction = 0.5 - 0.2 * k;
    }
    const auto table = make_pair_table<Law>(m);
    const PairBatch input = random_batch(17 + materials, materials);
    const SimdLevel best = best_simd_level();
    int slipping = 0, levels = 0;
    std::string skipped;
    for (const SimdLevel level : {SimdLevel::baseline, SimdLevel::avx2, SimdLevel::avx512}) {
        if (level > best) {
            skipped += std::string(skipped.empty() ? "" : ", ") + simd_level_name(level);
            continue;
        }
        set_simd_level(level);
        ASSERT_EQ(simd_level(), level);
        SCOPED_TRACE(simd_level_name(level));
        PairBatch b = input;
        evaluate_pairs(b, ContactLawTable(table), dt);
        ++levels;
        for (int e = 0; e < b.size; ++e) {
            const auto& p = materials == 1 ? table.pairs[0] : table.pairs[input.pair_index[e]];
            const Expected want = scalar_law<Law>(input, e, p);
            slipping += want.slip;
            expect_bits(b.fx[e], want.force.x(), "force x", e);
            expect_bits(b.fy[e], want.force.y(), "force y", e);
            expect_bits(b.fz[e], want.force.z(), "force z", e);
            expect_bits(b.ax[e], want.arm.x(), "arm torque x", e);
            expect_bits(b.ay[e], want.arm.y(), "arm torque y", e);
            expect_bits(b.az[e], want.arm.z(), "arm torque z", e);
            expect_bits(b.sx[e], want.spring.x(), "spring x", e);
            expect_bits(b.sy[e], want.spring.y(), "spring y", e);
            expect_bits(b.sz[e], want.spring.z(), "spring z", e);
            expect_bits(b.friction_load[e], want.friction_load, "friction load", e);
            expect_bits(b.overlap[e], want.overlap, "overlap", e);
        }
    }
    set_simd_level(best);
    // say which copies this processor could not run: a pass here covers only the others
    if (!skipped.empty())
        std::printf("PairBatch: levels not run on this processor (not supported): %s\n", skipped.c_str());
    ::testing::Test::RecordProperty("simd_levels_skipped", skipped.empty() ? "none" : skipped);
    EXPECT_GE(levels, 1);
    EXPECT_GT(slipping, levels * 10) << "the batch slips in part";
    EXPECT_LT(slipping, levels * (PairBatch::capacity - 10)) << "and sticks in part";
}

TEST(PairBatch, HertzMindlinGivesTheScalarLawsBitsAtEveryLevel) {
    check_every_level<HertzMindlin>(1);
    check_every_level<HertzMindlin>(2);
}

TEST(PairBatch, LinearSpringDashpotGivesTheScalarLawsBitsAtEveryLevel) {
    check_every_level<LinearSpringDashpot>(1);
    check_every_level<LinearSpringDashpot>(2);
}

TEST(PairBatch, HertzSjkrGivesTheScalarLawsBitsAtEveryLevel) {
    check_every_level<HertzSjkr>(1);
    check_every_level<HertzSjkr>(2);
}

TEST(PairBatch, ALowerLevelCanBeChosenButNotAHigherOne) {
    const SimdLevel best = best_simd_level();
    set_simd_level(SimdLevel::baseline);
    EXPECT_EQ(simd_level(), SimdLevel::baseline);
    set_simd_level(SimdLevel::avx512);
    EXPECT_EQ(simd_level(), best);
}

}  // namespace
}  // namespace cargodyn::dem
