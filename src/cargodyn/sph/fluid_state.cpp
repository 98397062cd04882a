#include "cargodyn/sph/fluid_state.hpp"

namespace cargodyn::sph {

void permute(particles::ParticleSet& set, FluidState& fluid,
             std::span<const std::uint32_t> order) {
    particles::permute(set, order);
    particles::permute_array(fluid.density, order);
}

}  // namespace cargodyn::sph
