// Initial liquid cargo: SPH particles on a cubic lattice of spacing dx inside each compartment of
// the tank, below a fill level, with the hydrostatic density of the Tait equation, so the fill
// starts in equilibrium (Monaghan 1994, J. Comput. Phys. 110:399, section 4; docs/models/sph.md,
// "Fill").
#pragma once

#include "cargodyn/geometry/triangle_mesh.hpp"
#include "cargodyn/particles/particle_set.hpp"
#include "cargodyn/sph/fluid_state.hpp"
#include "cargodyn/sph/sph_step.hpp"

#include <optional>
#include <vector>

namespace cargodyn::cargo {

/// How much liquid: exactly one of the three (checked in that order of precedence).
struct LiquidFillSpec {
    std::optional<double> depth;          ///< still depth above each compartment's floor [m]
    std::optional<double> fill_fraction;  ///< of each compartment's height [-]
    std::optional<double> mass;           ///< total, shared equally by compartments [kg]
};

/// Particles and their densities, index for index.
struct LiquidFill {
    particles::ParticleSet particles;  ///< material = compartment index, mass = rho dx^3
    sph::FluidState fluid;             ///< hydrostatic density rho(p = rho0 g (z_s - z))
    std::vector<double> surface_height;  ///< still free surface z_s per compartment [m, tank]
};

/// Fill `mesh` (tank frame, z up, one region per compartment) with the liquid of `config`.
/// Lattice planes sit dx/2 inside the compartment's bounding box, centred in x and y; a site is
/// kept when it lies inside the compartment, at least dx/2 from its walls and below the level
/// (whole layers). `gravity` [m/s^2] sets the hydrostatic density. Throws GeometryError when a
/// compartment gets no particle or the mass does not fit.
LiquidFill fill_liquid(const geometry::TriangleMesh& mesh, const sph::SphConfig& config,
                       const LiquidFillSpec& spec, double gravity = standard_gravity);

}  // namespace cargodyn::cargo
