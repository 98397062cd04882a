// Parametric tank surfaces (box, horizontal cylinder) with transverse baffles, one closed
// outward surface per compartment. Reference: docs/models/tank_geometry.md (dimensions,
// equal-area polygon for the cylinder).
#pragma once

#include "cargodyn/geometry/triangle_mesh.hpp"

namespace cargodyn::geometry {

/// Rectangular tank centred on the origin: x in [-length/2, length/2] (driving direction), y
/// across the width, z up. Full-height transverse baffles of thickness baffle_thickness split
/// it into `compartments` boxes of equal interior length (length - (N-1) t) / N; each
/// compartment is a closed outward surface of 12 triangles with region = compartment index,
/// numbered from -x to +x. The baffle is the gap between two adjacent compartment surfaces.
/// Throws GeometryError for non-positive sizes, compartments < 1, negative thickness or
/// baffles that leave no interior length.
/// @param length  outer length along x [m]
/// @param width   interior width along y [m]
/// @param height  interior height along z [m]
/// @param baffle_thickness  thickness of each baffle along x [m]
TriangleMesh make_box_tank(double length, double width, double height, int compartments,
                           double baffle_thickness);

/// Horizontal cylindrical tank along x, centred on the origin, with `segments`-sided polygonal
/// cross-section in the y-z plane (a flat side at the bottom). The polygon's circumradius is
/// R = radius sqrt(2 pi / (n sin(2 pi / n))), so its AREA equals pi radius^2 and each
/// compartment encloses exactly pi radius^2 l (l its interior length, as for the box). End caps
/// are fans around a vertex on the axis. Throws GeometryError as make_box_tank does, and for
/// segments < 3.
/// @param radius  radius of the circle whose area the polygon keeps [m]
/// @param length  outer length along x [m]
/// @param baffle_thickness  thickness of each baffle along x [m]
TriangleMesh make_cylinder_tank(double radius, double length, int compartments,
                                double baffle_thickness, int segments);

/// Circumradius [m] of the regular n-gon whose area is pi radius^2.
double equal_area_circumradius(double radius, int segments);

}  // namespace cargodyn::geometry
