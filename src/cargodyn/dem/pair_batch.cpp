// Built with -ffp-contract=off and -fno-math-errno (CMakeLists.txt): no fused multiply-add, so
// each lane rounds as the scalar loop does, and sqrt needs no errno call, so it vectorises.
#include "cargodyn/dem/pair_batch.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

// one copy of the law per instruction set (run_avx512, run_avx2, run_baseline below); the law is
// inlined into each, so each is vectorised for its set
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CARGODYN_TARGET(arch) [[gnu::target(arch)]]
#define CARGODYN_HAVE_LEVELS 1
#else
#define CARGODYN_TARGET(arch)
#define CARGODYN_HAVE_LEVELS 0
#endif

namespace cargodyn::dem {
namespace {

// Eigen sums the three terms of a 3-vector dot product or squared norm as (e0 + e1) + e2 (checked
// by the bit-for-bit test); so must we
inline double sum3(double a, double b, double c) { return (a + b) + c; }

/// One lane: the operations of DemStep's scalar pair loop and tangential_force(), in their
/// order, with the branches written as selects.
template <class Law, bool uniform>
[[gnu::always_inline]] inline void evaluate_all(PairBatch& b, const typename Law::Pair* table,
                                                double dt) {
    const int n = b.size;
#pragma omp simd
    for (int e = 0; e < n; ++e) {
        const typename Law::Pair& p = uniform ? table[0] : table[b.pair_index[e]];
        const double range = b.ri[e] + b.rj[e];
        const double dist = std::sqrt(b.dist2[e]);
        const double nx = b.dx[e] / dist, ny = b.dy[e] / dist, nz = b.dz[e] / dist;
        const double overlap = range - dist;
        const double r_eff = b.ri[e] * b.rj[e] / range;
        const double m_eff = b.mi[e] * b.mj[e] / (b.mi[e] + b.mj[e]);

        // relative velocity of i's contact point: v_i - v_j - (r_i w_i + r_j w_j) x n
        const double vrx = b.vx[e] - (b.wy[e] * nz - b.wz[e] * ny);
        const double vry = b.vy[e] - (b.wz[e] * nx - b.wx[e] * nz);
        const double vrz = b.vz[e] - (b.wx[e] * ny - b.wy[e] * nx);
        const double vn = sum3(vrx * nx, vry * ny, vrz * nz);
        const double vtx = vrx - vn * nx, vty = vry - vn * ny, vtz = vrz - vn * nz;
        const auto law =
            Law::evaluate(p, NormalContact{overlap, dist, b.ri[e], b.rj[e], r_eff, m_eff, vn});

        // the spring turned into the tangent plane at its old length
        double sx = b.sx[e], sy = b.sy[e], sz = b.sz[e];
        const double length2 = sum3(sx * sx, sy * sy, sz * sz);
        const double sd = sum3(sx * nx, sy * ny, sz * nz);
        const double px = sx - sd * nx, py = sy - sd * ny, pz = sz - sd * nz;
        const double projected2 = sum3(px * px, py * py, pz * pz);
        const double scale = std::sqrt(length2 / (projected2 > 0.0 ? projected2 : 1.0));
        const bool turn = length2 > 0.0, rescale = turn && projected2 > 0.0;
        sx = rescale ? px * scale : (turn ? px : sx);
        sy = rescale ? py * scale : (turn ? py : sy);
        sz = rescale ? pz * scale : (turn ? pz : sz);
        sx = sx + vtx * dt, sy = sy + vty * dt, sz = sz + vtz * dt;
        double ftx = -law.kt * sx - law.ct * vtx;
        double fty = -law.kt * sy - law.ct * vty;
        double ftz = -law.kt * sz - law.ct * vtz;

        // Coulomb cap: slip, and the spring holds exactly the capped force
        const double cap = p.mu * std::abs(law.friction_load);
        const double ft2 = sum3(ftx * ftx, fty * fty, ftz * ftz);
        const bool slip = ft2 > cap * cap;
        const double shrink = cap / std::sqrt(slip ? ft2 : 1.0);
        ftx = slip ? ftx * shrink : ftx;
        fty = slip ? fty * shrink : fty;
        ftz = slip ? ftz * shrink : ftz;
        const bool has_kt = law.kt > 0.0;
        const double kt = has_kt ? law.kt : 1.0;
        b.sx[e] = slip ? (has_kt ? -ftx / kt : 0.0) : sx;
        b.sy[e] = slip ? (has_kt ? -fty / kt : 0.0) : sy;
        b.sz[e] = slip ? (has_kt ? -ftz / kt : 0.0) : sz;

        b.fx[e] = law.normal_force * nx + ftx;
        b.fy[e] = law.normal_force * ny + fty;
        b.fz[e] = law.normal_force * nz + ftz;
        b.ax[e] = -(ny * ftz - nz * fty);
        b.ay[e] = -(nz * ftx - nx * ftz);
        b.az[e] = -(nx * fty - ny * ftx);
        b.friction_load[e] = law.friction_load;
        b.overlap[e] = overlap;
    }
}

template <class Law>
using Kernel = void (*)(PairBatch&, const typename Law::Pair*, bool, double);

template <class Law>
void run_baseline(PairBatch& b, const typename Law::Pair* table, bool uniform, double dt) {
    uniform ? evaluate_all<Law, true>(b, table, dt) : evaluate_all<Law, false>(b, table, dt);
}
template <class Law>
CARGODYN_TARGET("arch=x86-64-v3")
void run_avx2(PairBatch& b, const typename Law::Pair* table, bool uniform, double dt) {
    uniform ? evaluate_all<Law, true>(b, table, dt) : evaluate_all<Law, false>(b, table, dt);
}
template <class Law>
CARGODYN_TARGET("arch=x86-64-v4")
void run_avx512(PairBatch& b, const typename Law::Pair* table, bool uniform, double dt) {
    uniform ? evaluate_all<Law, true>(b, table, dt) : evaluate_all<Law, false>(b, table, dt);
}

SimdLevel detect() {
#if CARGODYN_HAVE_LEVELS
    __builtin_cpu_init();
    if (__builtin_cpu_supports("x86-64-v4")) return SimdLevel::avx512;
    if (__builtin_cpu_supports("x86-64-v3")) return SimdLevel::avx2;
#endif
    return SimdLevel::baseline;
}

std::atomic<SimdLevel>& level() {
    static std::atomic<SimdLevel> chosen{detect()};
    return chosen;
}

template <class Law>
Kernel<Law> kernel() {
    switch (level().load(std::memory_order_relaxed)) {
        case SimdLevel::avx512:
            return run_avx512<Law>;
        case SimdLevel::avx2:
            return run_avx2<Law>;
        case SimdLevel::baseline:
            break;
    }
    return run_baseline<Law>;
}

}  // namespace

SimdLevel best_simd_level() {
    static const SimdLevel best = detect();
    return best;
}

SimdLevel simd_level() { return level().load(); }

void set_simd_level(SimdLevel wanted) {
    level().store(std::min(wanted, best_simd_level()));
}

const char* simd_level_name(SimdLevel l) {
    switch (l) {
        case SimdLevel::avx512:
            return "x86-64-v4 (AVX-512)";
        case SimdLevel::avx2:
            return "x86-64-v3 (AVX2)";
        case SimdLevel::baseline:
            break;
    }
    return "baseline";
}

void evaluate_pairs(PairBatch& batch, const ContactLawTable& table, double dt) {
    // every law of the list gets its three copies here, from the variant: nothing to add per law
    std::visit(
        [&](const auto& t) {
            using Law = typename std::decay_t<decltype(t)>::law;
            kernel<Law>()(batch, t.pairs.data(), t.materials == 1, dt);
        },
        table);
}

}  // namespace cargodyn::dem
