// Free surface of a liquid as a triangle mesh, for pictures: the particles are rasterised as
// spheres into a narrow-band level set, eroded back to the particles' own volume and meshed at
// the zero crossing, all by OpenVDB (Museth 2013, ACM TOG 32:27; tools::ParticlesToLevelSet,
// tools::LevelSetFilter::offset, tools::volumeToMesh). Reference: docs/models/sph.md, "Free
// surface". Not used by the physics.
#pragma once

#include "cargodyn/core/types.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace cargodyn::sph {

struct SurfaceMesh {
    std::vector<Vec3> vertices;                            ///< [m, frame of the particles]
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< outward-facing
};

/// Parameters of the reconstruction.
struct SurfaceOptions {
    double spacing = 0.01;         ///< particle spacing dx [m]
    double sphere_ratio = 1.0;     ///< rasterised sphere radius / dx (1 closes the lattice gaps) [-]
    double voxel_ratio = 0.5;      ///< voxel edge / dx [-]
    /// erosion after rasterising / dx [-]: at voxel dx/2 the union of the spheres of radius dx
    /// comes out about dx/3 beyond the particle cells; dx/4 puts it back within dx/10 (tested)
    double offset_ratio = 0.25;
};

/// True when this build has OpenVDB (extract_free_surface works).
bool free_surface_available();

/// The surface of the union of the particles at `x` (see the top). Throws SimulationError when
/// the build has no OpenVDB or an option is out of range.
SurfaceMesh extract_free_surface(std::span<const Vec3> x, const SurfaceOptions& options);

}  // namespace cargodyn::sph
