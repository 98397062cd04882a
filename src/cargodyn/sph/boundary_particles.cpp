#include "cargodyn/sph/boundary_particles.hpp"

#include "cargodyn/geometry/closest_point.hpp"
#include "cargodyn/geometry/point_in_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cargodyn::sph {

CompartmentLattice compartment_lattice(const geometry::TriangleMesh& part, double dx) {
    const geometry::BoundingBox box = geometry::bounding_box(part);
    CompartmentLattice l;
    l.spacing = dx;
    for (int d = 0; d < 3; ++d) {
        const double extent = box.max[d] - box.min[d];
        l.count[d] = static_cast<int>(std::floor(extent / dx + 1e-9));
        l.start[d] = box.min[d] + (d < 2 ? 0.5 * (extent - l.count[d] * dx) : 0.0) + 0.5 * dx;
    }
    return l;
}

BoundaryParticles sample_boundary(const geometry::TriangleMesh& mesh, double dx,
                                  double thickness) {
    BoundaryParticles out;
    const geometry::PointInMesh inside(mesh);
    const int regions = geometry::region_count(mesh);
    const int layers = static_cast<int>(std::ceil(thickness / dx));

    for (int r = 0; r < regions; ++r) {
        const auto part = geometry::extract_region(mesh, r);
        const CompartmentLattice l = compartment_lattice(part, dx);

        // distance from a site outside the compartment to its surface, by brute force over the
        // compartment's triangles (done once; tanks have few triangles)
        const auto distance = [&](const Vec3& p) {
            double best = std::numeric_limits<double>::max();
            for (const auto& t : part.triangles) {
                const auto c = geometry::closest_point_on_triangle(
                    p, part.vertices[t[0]], part.vertices[t[1]], part.vertices[t[2]]);
                best = std::min(best, (c.point - p).squaredNorm());
            }
            return std::sqrt(best);
        };
        for (int k = -layers; k < l.count[2] + layers; ++k)
            for (int j = -layers; j < l.count[1] + layers; ++j)
                for (int i = -layers; i < l.count[0] + layers; ++i) {
                    const Vec3 p = l.start + dx * Vec3(i, j, k);
                    if (inside.contains(p)) continue;  // fluid side of this or another compartment
                    if (distance(p) >= thickness) continue;
                    out.x.push_back(p);
                    out.region.push_back(static_cast<std::uint16_t>(r));
                }
    }
    return out;
}

}  // namespace cargodyn::sph
