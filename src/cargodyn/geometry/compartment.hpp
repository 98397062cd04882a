// Per-compartment extent and volume of a tank mesh: what the lattice fill and the fill-fraction
// arithmetic need before any particle exists. Reference: docs/models/tank_geometry.md.
#pragma once

#include "cargodyn/geometry/triangle_mesh.hpp"

#include <vector>

namespace cargodyn::geometry {

/// One compartment (mesh region) of a tank.
struct Compartment {
    int region = 0;       ///< region index in TriangleMesh::region
    Vec3 min;             ///< lower corner of the axis-aligned interior bounds [m, mesh frame]
    Vec3 max;             ///< upper corner of the axis-aligned interior bounds [m, mesh frame]
    double volume = 0.0;  ///< enclosed volume [m^3]
    Vec3 centroid;        ///< centroid of the enclosed volume [m, mesh frame]
};

/// Compartments of a tank ordered by region index, one per region that has triangles.
/// Bounds are those of the region's vertices, which for a closed surface bound its interior.
std::vector<Compartment> compartments(const TriangleMesh& mesh);

}  // namespace cargodyn::geometry
