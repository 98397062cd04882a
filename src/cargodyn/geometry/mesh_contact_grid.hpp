// Sphere-against-tank-wall contact query, the hot path of DEM and SPH wall contact: a uniform
// hash grid of triangle references built once, closest features (Ericson 2005, 5.1.5) and
// angle-weighted pseudo-normals for the side (Baerentzen & Aanaes, IEEE TVCG 11 (2005) 243).
// Reference: docs/models/tank_geometry.md (the one-contact-per-feature rule).
#pragma once

#include "cargodyn/geometry/triangle_mesh.hpp"
#include "cargodyn/geometry/wall_contact.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace cargodyn::geometry {

/// Wall-contact query for spheres inside a tank mesh, built once; find_contacts is const,
/// thread-safe, allocation-free and never throws.
///
/// Design note. The contact rule: a sphere gets one contact per local minimum of the distance
/// from its centre to the surface within its radius. The closest point on each nearby triangle
/// is found with its feature (face, edge, vertex); an edge or vertex point is kept only when no
/// triangle incident to that edge or vertex has a closer point (tested exactly with the
/// triangle's inward edge normals and edge directions), so on a flat wall made of many
/// triangles only the face under the centre remains, in a concave box corner the three faces
/// remain, and on a convex ridge the ridge edge remains. Edges and vertices shared by triangles
/// have one id; an edge or vertex point straight below the centre along an incident face's
/// normal (a tie on a flat wall) is reported as that face; contacts whose points coincide are
/// merged, preferring face, then edge, then vertex. Contacts come only from the sphere's home
/// region: the compartment whose surface has the centre inside (judged at that region's nearest
/// contact with the feature's pseudo-normal), else the region of the nearest contact, so a sphere
/// next to a baffle is not pushed by the neighbouring compartment's surface. The grid stores, per
/// cell of edge h = max(2 r_max, diagonal / 512), every triangle within r_max + h sqrt(3) / 2 of
/// the cell centre, so a query reads the one cell holding the centre. A bounding-volume hierarchy
/// was the alternative: no memory per empty-space cell but a logarithmic descent per query, slower
/// for the uniform particle sizes of a cargo.
class MeshContactGrid {
  public:
    /// Builds the grid for spheres of radius up to max_sphere_radius [m]. Throws GeometryError for
    /// a mesh without triangles, non-finite vertices, indices out of range, degenerate triangles
    /// or a non-positive radius. The mesh need not outlive the grid (it is copied).
    MeshContactGrid(const TriangleMesh& mesh, double max_sphere_radius);

    /// All contacts of the sphere (centre [m, mesh frame], radius [m] <= max_sphere_radius) with
    /// the mesh, at most one per feature, deepest first when more than max_out exist; returns the
    /// count written to out (<= max_out). A non-finite centre gives no contact.
    int find_contacts(const Vec3& centre, double radius, WallContact* out, int max_out) const;

    /// Every triangle closer than `reach` [m] (<= max_sphere_radius) to `centre` [m, mesh frame],
    /// in increasing index: a per-sphere candidate list, like a Verlet list, for find_contacts
    /// below. Writes up to max_out indices and returns how many there are (possibly more).
    int near_triangles(const Vec3& centre, double reach, std::uint32_t* out, int max_out) const;
    /// find_contacts restricted to `triangles`, from near_triangles(c, reach): the same contacts,
    /// bit for bit, as find_contacts(centre, radius, out, max_out) while
    /// |centre - c| + radius <= reach (a triangle the sphere touches is then in the list, and the
    /// others are rejected by the query anyway). Skips the hash lookup and the far triangles.
    int find_contacts(const Vec3& centre, double radius, std::span<const std::uint32_t> triangles,
                      WallContact* out, int max_out) const;

    /// Kind of the feature with this id (ids: faces 0..T-1, then edges, then vertices).
    FeatureKind feature_kind(std::uint32_t feature) const;
    /// Number of feature ids (triangles + edges + vertices).
    std::uint32_t feature_count() const;
    /// Largest sphere radius the grid answers for [m].
    double max_sphere_radius() const { return max_radius_; }
    /// Edge of a grid cell [m].
    double cell_size() const { return cell_; }

  private:
    struct Triangle {
        Vec3 a, b, c;
        Vec3 normal;              ///< unit outward normal
        Vec3 edge_inward[3];      ///< unit, in plane, perpendicular to edge k, into the triangle
        std::uint32_t edge[3];    ///< edge index of edge k (corner k to k+1)
        std::uint32_t vertex[3];  ///< vertex index of corner k
        int region;
    };
    struct Candidate;

    void build_topology(const TriangleMesh& mesh);
    void build_grid(const TriangleMesh& mesh);
    bool is_local_minimum(const Candidate& c, const Vec3& centre) const;
    void snap_to_face(Candidate& c, const Vec3& centre) const;
    int contacts_among(const Vec3& centre, double radius, const std::uint32_t* first,
                       const std::uint32_t* last, WallContact* out, int max_out) const;
    std::int64_t find_cell(const Vec3& p) const;

    double max_radius_;
    double cell_ = 1.0;
    double merge_distance_ = 0.0;  ///< contact points closer than this coincide [m]
    Vec3 origin_ = Vec3::Zero();   ///< corner of cell (0, 0, 0) [m]
    std::int64_t cells_per_axis_[3] = {1, 1, 1};

    std::vector<Triangle> triangles_;
    std::vector<Vec3> vertices_;
    std::vector<Vec3> edge_pseudo_normal_;        ///< unit, sum of incident face normals
    std::vector<Vec3> vertex_pseudo_normal_;      ///< unit, angle-weighted sum of face normals
    std::vector<std::uint32_t> edge_start_;       ///< CSR into edge_incident_
    std::vector<std::uint32_t> edge_incident_;    ///< 3 * triangle + local edge
    std::vector<std::uint32_t> vertex_start_;     ///< CSR into vertex_incident_
    std::vector<std::uint32_t> vertex_incident_;  ///< 3 * triangle + corner

    // open-addressing hash of occupied cells: key -> [start, start + count) in cell_items_
    int hash_bits_ = 4;  ///< log2 of the slot count
    std::vector<std::uint64_t> slot_key_;
    std::vector<std::uint32_t> slot_start_;
    std::vector<std::uint32_t> slot_count_;
    std::vector<std::uint32_t> cell_items_;
};

}  // namespace cargodyn::geometry
