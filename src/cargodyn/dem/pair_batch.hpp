// The contact law over a batch of touching pair slots at once, component by component, so that
// the compiler runs it in SIMD registers (AVX-512 or AVX2 where the processor has them, chosen
// when the program starts; the baseline copy for any x86-64).
//
// Design note: the scalar pair loop of DemStep evaluated one slot at a time with a branch on
// "touching" that the processor mispredicts about every other slot, and its arithmetic ran one
// double per instruction. The batched loop gathers the touching slots' inputs into the arrays
// below (structure of arrays), evaluates the law over them in one vectorised loop, and scatters
// the results in slot order. Every lane does the scalar loop's operations in the scalar loop's
// order (no fused multiply-add: the file is built with -ffp-contract=off; sqrt and division are
// exact in SIMD), so the two give the same bits; the scalar loop stays as the oracle
// (dem::ReferenceStep with ReferencePairs::scalar; PairBatch.* in tests/unit/dem/pair_batch_test.cpp, BatchedPairs.* in
// tests/unit/dem/step_variants_test.cpp).
#pragma once

#include "cargodyn/dem/contact_law.hpp"

#include <cstdint>

namespace cargodyn::dem {

/// Touching pair slots, gathered for one evaluation of the law. Particle i is the slot's owner,
/// j its partner; vectors are split into components.
struct PairBatch {
    static constexpr int capacity = 128;  ///< slots per evaluation: the arrays stay in L1 cache

    // inputs
    alignas(64) double dx[capacity], dy[capacity], dz[capacity];  ///< x_i - x_j [m]
    alignas(64) double dist2[capacity];                          ///< |x_i - x_j|^2 [m^2]
    alignas(64) double ri[capacity], rj[capacity];               ///< radii [m]
    alignas(64) double mi[capacity], mj[capacity];               ///< masses [kg]
    alignas(64) double vx[capacity], vy[capacity], vz[capacity];  ///< v_i - v_j [m/s]
    /// r_i omega_i + r_j omega_j [m/s]: the spin part of the contact-point velocity
    alignas(64) double wx[capacity], wy[capacity], wz[capacity];
    alignas(64) std::uint32_t pair_index[capacity];  ///< entry of the law's pair table
    // tangential spring [m]: in before the step, out after
    alignas(64) double sx[capacity], sy[capacity], sz[capacity];
    // outputs
    alignas(64) double fx[capacity], fy[capacity], fz[capacity];  ///< force on i [N]
    alignas(64) double ax[capacity], ay[capacity], az[capacity];  ///< -(n x F_t) [N]
    alignas(64) double friction_load[capacity];  ///< NormalForce::friction_load [N]
    alignas(64) double overlap[capacity];                         ///< [m]

    int size = 0;
};

/// The instruction sets the law is built for; the best one the processor has is used unless a
/// test asks for a lower one.
enum class SimdLevel { baseline, avx2, avx512 };
SimdLevel best_simd_level();
SimdLevel simd_level();
/// Use `level`, or the best the processor has if that is lower (tests run each in turn).
void set_simd_level(SimdLevel level);
const char* simd_level_name(SimdLevel level);

/// Evaluate the law of `table` for entries [0, size) of `batch`: springs advanced, forces out.
/// Entry e uses the table's entry pair_index[e] (with one material, every entry uses entry 0).
void evaluate_pairs(PairBatch& batch, const ContactLawTable& table, double dt);

}  // namespace cargodyn::dem
