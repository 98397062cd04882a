// The SPH fields that the DEM particle set does not carry, kept parallel to a ParticleSet (index
// i here is particle i there) and permuted with it. Reference: docs/models/sph.md, "State".
//
// Design note: adding density to ParticleSet would give every granular particle a field it never
// reads and change the checkpoint layout of the granular cargo; a parallel array that sph/
// permutes together with the set (permute() below, called wherever the set is re-sorted) keeps
// the DEM side untouched. Pressure is not stored: it is a function of density (TaitEquation).
#pragma once

#include "cargodyn/particles/particle_set.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace cargodyn::sph {

struct FluidState {
    std::vector<double> density;  ///< rho, advanced by the continuity equation [kg/m^3]

    std::size_t size() const { return density.size(); }
};

/// Reorder the set and the fluid state together: new[i] = old[order[i]].
void permute(particles::ParticleSet& set, FluidState& fluid, std::span<const std::uint32_t> order);

}  // namespace cargodyn::sph
