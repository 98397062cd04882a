#include "cargodyn/sph/boundary_particles.hpp"

#include "cargodyn/geometry/closest_point.hpp"
#include "cargodyn/geometry/point_in_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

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

        // closest point of the compartment's surface to a site outside it and the unit normal of
        // its triangle, by brute force over the compartment's triangles (done once; tanks have
        // few triangles)
        struct Closest {
            Vec3 point, normal;
        };
        const auto closest = [&](const Vec3& p) {
            double best = std::numeric_limits<double>::max();
            Closest out{p, Vec3::UnitZ()};
            for (const auto& t : part.triangles) {
                const Vec3& a = part.vertices[t[0]];
                const Vec3& b = part.vertices[t[1]];
                const Vec3& c = part.vertices[t[2]];
                const auto q = geometry::closest_point_on_triangle(p, a, b, c);
                const double d2 = (q.point - p).squaredNorm();
                if (d2 < best) best = d2, out = {q.point, (b - a).cross(c - a).normalized()};
            }
            return out;
        };
        // a site behind a face (within 15 deg of its normal, which takes in the seams of a
        // polygonal cylinder of 24 sides or more) moves along the normal to the middle of its
        // layer, (n + 1/2) dx behind the wall, so that a wall not aligned with the lattice is
        // smooth rather than a staircase; a lattice-aligned flat wall's sites are there already.
        // Sites further off an edge or corner stay where they are: moved onto shells round a
        // sharp edge they would crowd it (two-dimensional boxes sloshed at four times their
        // frequency); by a right-angled edge a site within 15 deg of a face normal moves by at
        // most 0.05 dx.
        const double behind_a_face = std::cos(15.0 * std::numbers::pi / 180.0);
        for (int k = -layers; k < l.count[2] + layers; ++k)
            for (int j = -layers; j < l.count[1] + layers; ++j)
                for (int i = -layers; i < l.count[0] + layers; ++i) {
                    const Vec3 p = l.start + dx * Vec3(i, j, k);
                    if (inside.contains(p)) continue;  // fluid side of this or another compartment
                    const Closest c = closest(p);
                    const double d = (p - c.point).norm();
                    if (d >= thickness) continue;
                    const bool face =
                        d > 1e-9 * dx && std::abs((p - c.point).dot(c.normal)) > behind_a_face * d;
                    const double layer = (std::floor(d / dx) + 0.5) * dx;
                    out.x.push_back(face ? Vec3(c.point + (p - c.point) * (layer / d)) : p);
                    out.region.push_back(static_cast<std::uint16_t>(r));
                }
    }
    return out;
}

}  // namespace cargodyn::sph
