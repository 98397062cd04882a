#include "cargodyn/sph/fluid_state.hpp"

namespace cargodyn::sph {

void permute(particles::ParticleSet& set, FluidState& fluid,
             std::span<const std::uint32_t> order) {
    particles::permute(set, order);
    std::vector<double> out(fluid.density.size());
    for (std::size_t i = 0; i < order.size(); ++i) out[i] = fluid.density[order[i]];
    fluid.density.swap(out);
}

}  // namespace cargodyn::sph
