// The reference DEM step: the oracle the production step (DemStep::step) is tested against bit
// for bit, and the stage profile of the benchmark. One parallel loop per stage, each timed —
// first half-kick and drift, neighbour lists, pair forces, wall forces, body forces, second
// half-kick, check — and, on request, the scalar pair loop (one slot at a time) instead of the
// SIMD batch. Kept apart from the production class as Jolt keeps its brute-force broad phase
// beside the quad tree (house-style B.14); it runs on a DemStep's state, so the two can be
// swapped at any step (cargo::ParticleCargo::use_reference_step).
#pragma once

#include "cargodyn/dem/dem_step.hpp"

namespace cargodyn::dem {

/// How the reference step evaluates the pair forces.
enum class ReferencePairs {
    batched,  ///< the production SIMD batch (pair_batch.hpp): the staged step alone differs
    scalar,   ///< one slot at a time, the law on Eigen vectors: the oracle of the batch
};

class ReferenceStep {
  public:
    explicit ReferenceStep(ReferencePairs pairs = ReferencePairs::batched) : pairs_(pairs) {}

    /// One step of `dem`'s particles, as DemStep::step takes it, stage by stage.
    void step(DemStep& dem, particles::ParticleSet& set, const FrameLoads& loads, double dt,
              double damping_rate = 0.0) const;
    ReferencePairs pairs() const { return pairs_; }

  private:
    void compute_forces(DemStep& dem, particles::ParticleSet& set, const FrameLoads& loads,
                        double dt, double damping_rate) const;
    static void integrate_first_half(particles::ParticleSet& set, double dt);
    static void integrate_velocity_half(particles::ParticleSet& set, double dt);
    static void update_neighbors(DemStep& dem, particles::ParticleSet& set);
    template <class Law, bool rolling, class Table>
    static void scalar_pair_forces(DemStep& dem, particles::ParticleSet& set, const Table& table,
                                   double dt);
    template <class Law, class Table>
    static void add_wall_forces(DemStep& dem, particles::ParticleSet& set, const Table& table,
                                double dt);
    static void add_body_forces(DemStep& dem, particles::ParticleSet& set,
                                const FrameLoads& loads, double damping_rate);
    static void check(const DemStep& dem, const particles::ParticleSet& set, Stage after);

    ReferencePairs pairs_;
};

}  // namespace cargodyn::dem
