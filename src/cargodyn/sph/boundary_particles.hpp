// Fixed boundary particles sampled from the tank mesh for the generalised wall boundary condition
// of Adami, Hu & Adams 2012 (J. Comput. Phys. 231:7057, eqs. 22-28): layers of particles behind
// each compartment's walls, on the compartment's fill lattice, whose pressure is extrapolated from
// the fluid each evaluation. Reference: docs/models/sph.md, "Walls".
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
    /// The method has no scenario parameters of its own (its backstop takes the penalty's).
    struct Parameters {
        bool operator==(const Parameters&) const = default;
    };
    static constexpr std::array<NumberParameter<Parameters>, 0> parameters{};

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
/// within `thickness` [m] of its surface and inside no other compartment.
BoundaryParticles sample_boundary(const geometry::TriangleMesh& mesh, double spacing,
                                  double thickness);

}  // namespace cargodyn::sph
