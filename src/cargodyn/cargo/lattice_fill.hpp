// Initial cargo: spheres on a face-centred cubic lattice inside each compartment of the tank,
// filled from the floor up to a fill fraction or a total mass, with a small seeded jitter.
#pragma once

#include "cargodyn/geometry/triangle_mesh.hpp"
#include "cargodyn/particles/particle_set.hpp"

#include <cstdint>
#include <optional>

namespace cargodyn::cargo {

struct FillSpec {
    double radius = 0.005;     ///< sphere radius [m]
    double density = 2500.0;   ///< solid density [kg/m^3]
    std::optional<double> fill_fraction;  ///< of each compartment's height [-]
    std::optional<double> mass;           ///< total cargo mass, shared equally by compartments [kg]
    double gap = 0.05;         ///< extra lattice spacing as a fraction of the diameter [-]
    double jitter = 0.02;      ///< random offset as a fraction of the radius [-]
    std::uint64_t seed = 1;
};

/// Fill `mesh` (tank frame; one region per compartment, or a single closed surface) with spheres.
/// Throws GeometryError when nothing fits or the requested mass does not fit.
particles::ParticleSet fill_lattice(const geometry::TriangleMesh& mesh, const FillSpec& spec);

}  // namespace cargodyn::cargo
