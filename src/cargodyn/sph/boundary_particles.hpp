// Fixed boundary particles sampled from the tank mesh for the generalised wall boundary condition
// of Adami, Hu & Adams 2012 (J. Comput. Phys. 231:7057, eqs. 22-28): layers of particles behind
// each compartment's walls, from the compartment's fill lattice moved along the wall normal to
// the layers' mid-planes, whose pressure is extrapolated from the fluid each evaluation.
// Reference: docs/models/sph.md, "Walls".
#pragma once

#include "cargodyn/core/model_parameter.hpp"
#include "cargodyn/core/types.hpp"
#include "cargodyn/geometry/triangle_mesh.hpp"

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace cargodyn::sph {

/// Positions of the boundary particles and the compartment each belongs to.
struct BoundaryParticles {
    static constexpr std::string_view keyword = "boundary_particles";  ///< wall = "..."
    /// The method's scenario parameters (its backstop takes the penalty's).
    struct Parameters {
        /// Share of the viscous pair terms (artificial and laminar) that act between fluid and
        /// boundary particles: 1 a no-slip wall (Adami et al. 2012), 0 a free-slip wall, whose
        /// pairs carry pressure only (sph.md, "Walls", eq. W7) [-].
        double wall_viscosity_factor = 0.0;
        bool operator==(const Parameters&) const = default;
    };
    static constexpr std::array<NumberParameter<Parameters>, 1> parameters = {{
        {.key = "wall_viscosity_factor", .member = &Parameters::wall_viscosity_factor,
         .max = 1.0, .min_open = false},
    }};

    std::vector<Vec3> x;                ///< [m, tank frame], static in the tank frame
    std::vector<std::uint16_t> region;  ///< compartment (mesh region) index

    std::size_t size() const { return x.size(); }
};

/// Lattice of one compartment, shared with the liquid fill: sites start[d] + i dx, where start is
/// dx/2 inside the compartment's bounding box, centred in x and y (so a box of whole cells puts
/// sites dx/2 from every wall). `count` is the number of whole cells per axis.
struct CompartmentLattice {
    Vec3 start;      ///< first site [m]
    int count[3];    ///< whole cells in x, y, z
    double spacing;  ///< dx [m]
};
CompartmentLattice compartment_lattice(const geometry::TriangleMesh& part, double spacing);

/// Sites of each compartment's lattice, extended outwards, that lie outside the compartment,
/// within `thickness` [m] of its surface and inside no other compartment. A site behind a face
/// (within 15 deg of its normal) is moved along the normal to the distance (n + 1/2) dx of its
/// layer n: lattice-aligned flat walls keep their sites, curved and oblique ones get smooth
/// layers instead of a staircase (which raised a cylinder's sloshing frequency by 3.6 % and
/// doubled its damping at 20 spacings per radius, sph.md, "Walls"); sites off sharp edges and
/// corners stay on the lattice.
BoundaryParticles sample_boundary(const geometry::TriangleMesh& mesh, double spacing,
                                  double thickness);

}  // namespace cargodyn::sph
