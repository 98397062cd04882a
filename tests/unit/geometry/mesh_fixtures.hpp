// Small meshes for the geometry tests: a box with finely subdivided faces and random diagonals
// (vertices of valence 4 to 8), and an extruded L whose inner corner is a convex ridge seen
// from inside.
#pragma once

#include "cargodyn/geometry/triangle_mesh.hpp"

#include <map>
#include <random>
#include <tuple>

namespace cargodyn::geometry::test {

/// Closed outward box [lo, hi] with each face split into n x n quads, each quad split along a
/// random diagonal (seeded). Vertices on shared edges are shared exactly.
inline TriangleMesh make_fine_box(const Vec3& lo, const Vec3& hi, int n, unsigned seed,
                                  int region = 0) {
    TriangleMesh mesh;
    std::map<std::tuple<int, int, int>, std::uint32_t> index;
    auto vertex = [&](int i, int j, int k) {
        const auto key = std::make_tuple(i, j, k);
        auto it = index.find(key);
        if (it != index.end()) return it->second;
        const Vec3 p(lo.x() + (hi.x() - lo.x()) * i / n, lo.y() + (hi.y() - lo.y()) * j / n,
                     lo.z() + (hi.z() - lo.z()) * k / n);
        const auto id = static_cast<std::uint32_t>(mesh.vertices.size());
        mesh.vertices.push_back(p);
        index.emplace(key, id);
        return id;
    };
    std::mt19937 rng(seed);
    auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
        // a b c d counter-clockwise seen from outside
        if (rng() % 2) {
            mesh.triangles.push_back({a, b, c});
            mesh.triangles.push_back({a, c, d});
        } else {
            mesh.triangles.push_back({a, b, d});
            mesh.triangles.push_back({b, c, d});
        }
    };
    for (int u = 0; u < n; ++u)
        for (int v = 0; v < n; ++v) {
            // -x and +x (u along y, v along z)
            quad(vertex(0, u, v), vertex(0, u, v + 1), vertex(0, u + 1, v + 1),
                 vertex(0, u + 1, v));
            quad(vertex(n, u, v), vertex(n, u + 1, v), vertex(n, u + 1, v + 1),
                 vertex(n, u, v + 1));
            // -y and +y (u along x, v along z)
            quad(vertex(u, 0, v), vertex(u + 1, 0, v), vertex(u + 1, 0, v + 1),
                 vertex(u, 0, v + 1));
            quad(vertex(u, n, v), vertex(u, n, v + 1), vertex(u + 1, n, v + 1),
                 vertex(u + 1, n, v));
            // -z and +z (u along x, v along y)
            quad(vertex(u, v, 0), vertex(u, v + 1, 0), vertex(u + 1, v + 1, 0),
                 vertex(u + 1, v, 0));
            quad(vertex(u, v, n), vertex(u + 1, v, n), vertex(u + 1, v + 1, n),
                 vertex(u, v + 1, n));
        }
    mesh.region.assign(mesh.triangles.size(), region);
    return mesh;
}

/// L-shaped prism: the polygon (0,0) (2,0) (2,1) (1,1) (1,2) (0,2) (0,1) in x-y, extruded over
/// z in [0, height]. The vertical edge at (1, 1) is a convex ridge seen from the cargo inside.
inline TriangleMesh make_l_prism(double height) {
    const double polygon[7][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 1}};
    TriangleMesh mesh;
    for (double z : {0.0, height})
        for (const auto& p : polygon) mesh.vertices.emplace_back(p[0], p[1], z);
    const std::uint32_t top = 7;
    // counter-clockwise cap triangles (seen from +z)
    const std::uint32_t cap[5][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 6}, {6, 3, 4}, {6, 4, 5}};
    for (const auto& t : cap) {
        mesh.triangles.push_back({t[0] + top, t[1] + top, t[2] + top});
        mesh.triangles.push_back({t[0], t[2], t[1]});
    }
    for (std::uint32_t i = 0; i < 7; ++i) {
        const std::uint32_t j = (i + 1) % 7;
        mesh.triangles.push_back({i, j, j + top});
        mesh.triangles.push_back({i, j + top, i + top});
    }
    return mesh;
}

}  // namespace cargodyn::geometry::test
