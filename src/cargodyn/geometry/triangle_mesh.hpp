// Indexed triangle surface of a tank, the geometry every wall query is built from, with its
// integral properties (divergence theorem) and the closed-and-oriented check that guards the
// boundary. Reference: docs/models/tank_geometry.md.
#pragma once

#include "cargodyn/core/types.hpp"
#include "cargodyn/geometry/bounding_box.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cargodyn::geometry {

/// Indexed triangle mesh in the tank frame. A tank is one or more closed surfaces (one per
/// compartment) whose triangles are ordered counter-clockwise seen from outside, so normals
/// (b - a) x (c - a) point away from the cargo.
struct TriangleMesh {
    std::vector<Vec3> vertices;                           ///< vertex positions [m, mesh frame]
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< corner indices into vertices
    std::vector<int> region;  ///< per triangle: compartment index >= 0; empty means all 0
};

/// Number of compartments: 1 + the largest region index (1 when region is empty, 0 when the
/// mesh has no triangles).
int region_count(const TriangleMesh& mesh);

/// Region of triangle t (0 when mesh.region is empty).
inline int region_of(const TriangleMesh& mesh, std::size_t t) {
    return mesh.region.empty() ? 0 : mesh.region[t];
}

/// Triangles of one region as a mesh of their own (vertices compacted, region cleared).
TriangleMesh extract_region(const TriangleMesh& mesh, int region);

/// Volume enclosed by the surface [m^3], sum over triangles of a . (b x c) / 6 (divergence
/// theorem); positive for outward orientation, negative for an inside-out surface.
double enclosed_volume(const TriangleMesh& mesh);

/// Centroid of the enclosed volume [m, mesh frame], sum of signed tetrahedra (o, a, b, c) with
/// o the bounding-box centre. Throws GeometryError when the enclosed volume is zero.
Vec3 volume_centroid(const TriangleMesh& mesh);

/// Unnormalised normal (b - a) x (c - a) of triangle t; its norm is twice the area [m^2].
Vec3 area_normal(const TriangleMesh& mesh, std::size_t t);

/// Bounding box of all vertices [m]; empty for a mesh without vertices.
BoundingBox bounding_box(const TriangleMesh& mesh);

/// Throws GeometryError naming `name` unless the mesh is a valid tank surface: vertex indices in
/// range, finite vertices, no degenerate triangle (area <= 1e-12 of its longest edge squared),
/// region empty or one entry per triangle, and each region a closed (every edge used by exactly
/// two triangles), consistently oriented (no edge used twice in the same direction) surface
/// with positive enclosed volume (outward normals). The message names the offending triangle or
/// edge with its vertex coordinates.
void check_closed_and_oriented(const TriangleMesh& mesh, const std::string& name);

/// Appends other to into (vertex indices shifted). Region indices are copied as they are; the
/// side that has none contributes region 0.
void merge(TriangleMesh& into, const TriangleMesh& other);

/// Moves every vertex by offset [m].
void translate(TriangleMesh& mesh, const Vec3& offset);

}  // namespace cargodyn::geometry
