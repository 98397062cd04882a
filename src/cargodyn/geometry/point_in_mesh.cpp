// Ray-casting point-in-mesh test with symbolic perturbation. References: Edelsbrunner & Muecke,
// ACM Trans. Graphics 9 (1990) 66-104 (simulation of simplicity); docs/models/tank_geometry.md.
#include "cargodyn/geometry/point_in_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace cargodyn::geometry {
namespace {

/// Sign (+1 or -1) of orient2d(u, w, p') in the (y, z) plane, p' = p + (eps, eps^2), for the
/// edge taken from vertex u to vertex w (u has the smaller index, so both triangles that share
/// the edge evaluate the same expression).
int perturbed_side(const Vec3& u, const Vec3& w, double py, double pz) {
    const double dy = w.y() - u.y();
    const double dz = w.z() - u.z();
    const double o = dy * (pz - u.z()) - dz * (py - u.y());
    if (o > 0.0) return 1;
    if (o < 0.0) return -1;
    // d(o)/d(eps) = -dz, then d(o)/d(eps^2) = dy; both zero only for a degenerate projection
    if (dz != 0.0) return dz < 0.0 ? 1 : -1;
    return dy > 0.0 ? 1 : -1;
}

}  // namespace

PointInMesh::PointInMesh(const TriangleMesh& mesh)
    : vertices_(mesh.vertices), region_count_(region_count(mesh)) {
    // triangles parallel to the ray never hold the perturbed ray: drop them
    BoundingBox box;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const Vec3 n = area_normal(mesh, t);
        if (n.x() == 0.0) continue;
        triangles_.push_back({tri, mesh.vertices[tri[0]], n, region_of(mesh, t)});
        for (auto v : tri) box.extend(mesh.vertices[v]);
    }
    if (triangles_.empty()) {
        cell_start_.assign(2, 0);
        return;
    }

    // about one triangle per cell, at most 512 cells a side
    y0_ = box.min.y();
    z0_ = box.min.z();
    const double extent_y = std::max(box.max.y() - y0_, 1e-300);
    const double extent_z = std::max(box.max.z() - z0_, 1e-300);
    const double cells_wanted =
        std::clamp(static_cast<double>(triangles_.size()), 1.0, 512.0 * 512.0);
    cell_ = std::sqrt(extent_y * extent_z / cells_wanted);
    cell_ = std::max({cell_, extent_y / 512.0, extent_z / 512.0});
    ny_ = std::clamp(static_cast<int>(extent_y / cell_) + 1, 1, 513);
    nz_ = std::clamp(static_cast<int>(extent_z / cell_) + 1, 1, 513);

    auto cell_range = [&](const ProjectedTriangle& t, int& iy0, int& iy1, int& iz0, int& iz1) {
        double ylo = INFINITY, yhi = -INFINITY, zlo = INFINITY, zhi = -INFINITY;
        for (auto v : t.vertex) {
            ylo = std::min(ylo, vertices_[v].y());
            yhi = std::max(yhi, vertices_[v].y());
            zlo = std::min(zlo, vertices_[v].z());
            zhi = std::max(zhi, vertices_[v].z());
        }
        iy0 = std::clamp(static_cast<int>(std::floor((ylo - y0_) / cell_)), 0, ny_ - 1);
        iy1 = std::clamp(static_cast<int>(std::floor((yhi - y0_) / cell_)), 0, ny_ - 1);
        iz0 = std::clamp(static_cast<int>(std::floor((zlo - z0_) / cell_)), 0, nz_ - 1);
        iz1 = std::clamp(static_cast<int>(std::floor((zhi - z0_) / cell_)), 0, nz_ - 1);
    };

    // counting sort of triangles into cells (CSR)
    cell_start_.assign(static_cast<std::size_t>(ny_) * nz_ + 1, 0);
    for (const auto& t : triangles_) {
        int iy0, iy1, iz0, iz1;
        cell_range(t, iy0, iy1, iz0, iz1);
        for (int iy = iy0; iy <= iy1; ++iy)
            for (int iz = iz0; iz <= iz1; ++iz) ++cell_start_[iy * nz_ + iz + 1];
    }
    for (std::size_t i = 1; i < cell_start_.size(); ++i) cell_start_[i] += cell_start_[i - 1];
    cell_items_.resize(cell_start_.back());
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t k = 0; k < triangles_.size(); ++k) {
        int iy0, iy1, iz0, iz1;
        cell_range(triangles_[k], iy0, iy1, iz0, iz1);
        for (int iy = iy0; iy <= iy1; ++iy)
            for (int iz = iz0; iz <= iz1; ++iz)
                cell_items_[fill[iy * nz_ + iz]++] = static_cast<std::uint32_t>(k);
    }
}

bool PointInMesh::inside_projection(const ProjectedTriangle& t, double y, double z) const {
    // the projected triangle's orientation is the sign of normal.x
    const int orientation = t.normal.x() > 0.0 ? 1 : -1;
    for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = t.vertex[k];
        const std::uint32_t j = t.vertex[(k + 1) % 3];
        const int side = i < j ? perturbed_side(vertices_[i], vertices_[j], y, z)
                               : -perturbed_side(vertices_[j], vertices_[i], y, z);
        if (side != orientation) return false;
    }
    return true;
}

template <class Add>
void PointInMesh::for_each_crossing(const Vec3& p, Add&& add) const {
    if (triangles_.empty() || !p.allFinite()) return;
    const double fy = std::floor((p.y() - y0_) / cell_);
    const double fz = std::floor((p.z() - z0_) / cell_);
    if (fy < 0.0 || fz < 0.0 || fy >= ny_ || fz >= nz_) return;
    const std::size_t cell = static_cast<std::size_t>(fy) * nz_ + static_cast<std::size_t>(fz);
    for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
        const ProjectedTriangle& t = triangles_[cell_items_[k]];
        if (!inside_projection(t, p.y(), p.z())) continue;
        // plane n . (x - a) = 0 solved for x at (p.y, p.z)
        const double x_hit =
            t.a.x() -
            (t.normal.y() * (p.y() - t.a.y()) + t.normal.z() * (p.z() - t.a.z())) / t.normal.x();
        if (x_hit > p.x()) add(t.region, t.normal.x() > 0.0 ? 1 : -1);
    }
}

int PointInMesh::winding_number(const Vec3& p, int region) const {
    int winding = 0;
    for_each_crossing(p, [&](int r, int sign) {
        if (r == region) winding += sign;
    });
    return winding;
}

int PointInMesh::region_containing(const Vec3& p) const {
    // few compartments: a fixed array covers the usual case without allocation
    constexpr int fixed = 32;
    int small[fixed] = {};
    std::vector<int> large;
    int* windings = small;
    if (region_count_ > fixed) {
        large.assign(region_count_, 0);
        windings = large.data();
    }
    for_each_crossing(p, [&](int r, int sign) { windings[r] += sign; });
    for (int r = 0; r < region_count_; ++r)
        if (windings[r] > 0) return r;
    return -1;
}

}  // namespace cargodyn::geometry
