// Which compartment, if any, holds a point: the inside test the lattice fill uses to place
// particles only within the tank. Ray casting along +x with signed crossings (winding number)
// and symbolic perturbation for rays through edges or vertices (Edelsbrunner & Muecke 1990,
// "Simulation of Simplicity"); reference: docs/models/tank_geometry.md.
#pragma once

#include "cargodyn/geometry/triangle_mesh.hpp"

#include <cstdint>
#include <vector>

namespace cargodyn::geometry {

/// Point-in-mesh test for each region (compartment) of a closed, outward-oriented mesh, built
/// once. Queries are const and thread-safe.
///
/// Design note: a ray along +x is cast from the point; each triangle it crosses adds the sign of
/// its normal's x component, which sums to the winding number (1 inside, 0 outside). A 2D grid
/// over (y, z) limits each query to the triangles whose projection may contain the point. The
/// ray is perturbed by (epsilon, epsilon^2) in (y, z), decided symbolically with each edge
/// evaluated in one canonical vertex order, so a ray through a shared edge or vertex (common for
/// lattice points in box tanks) is counted exactly once. The generalised winding number was the
/// alternative: robust without perturbation, but O(triangles) per query.
class PointInMesh {
  public:
    /// Builds the grid. The mesh should pass check_closed_and_oriented; an open mesh gives
    /// winding numbers that depend on the ray direction.
    explicit PointInMesh(const TriangleMesh& mesh);

    /// Winding number of region's surface about p: 1 inside, 0 outside, for a closed outward
    /// surface. A point exactly on the surface may count either way.
    int winding_number(const Vec3& p, int region) const;

    /// Region whose closed surface holds p, or -1 when none does.
    int region_containing(const Vec3& p) const;

    /// True when some region holds p.
    bool contains(const Vec3& p) const { return region_containing(p) >= 0; }

  private:
    struct ProjectedTriangle {
        std::array<std::uint32_t, 3> vertex;  ///< corner indices (for canonical edge order)
        Vec3 a;                               ///< first corner [m]
        Vec3 normal;                          ///< (b - a) x (c - a); normal.x() != 0
        int region;
    };

    /// Signed crossings of the perturbed +x ray from p, added per region into windings.
    template <class Add>
    void for_each_crossing(const Vec3& p, Add&& add) const;

    bool inside_projection(const ProjectedTriangle& t, double y, double z) const;

    std::vector<Vec3> vertices_;
    std::vector<ProjectedTriangle> triangles_;
    int region_count_ = 0;
    double y0_ = 0.0, z0_ = 0.0;             ///< grid origin in (y, z) [m]
    double cell_ = 1.0;                      ///< grid cell edge [m]
    int ny_ = 1, nz_ = 1;                    ///< grid cells along y and z
    std::vector<std::uint32_t> cell_start_;  ///< CSR offsets, ny_ * nz_ + 1
    std::vector<std::uint32_t> cell_items_;  ///< triangle indices per cell
};

}  // namespace cargodyn::geometry
