// Integral properties and validation of TriangleMesh. Reference: docs/models/tank_geometry.md
// (volume and centroid by the divergence theorem; closed-surface check by edge counting).
#include "cargodyn/geometry/triangle_mesh.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace cargodyn::geometry {
namespace {

std::string format_point(const Vec3& p) {
    return fmt::format("({:.9g}, {:.9g}, {:.9g})", p.x(), p.y(), p.z());
}

/// Uses of one undirected edge within one region.
struct EdgeUse {
    int forward = 0;   ///< triangles that traverse it from the smaller to the larger index
    int backward = 0;  ///< triangles that traverse it the other way
    std::uint32_t users[2] = {0, 0};  ///< the first two triangles that use it
};

std::uint64_t edge_key(std::uint32_t i, std::uint32_t j) {
    return (static_cast<std::uint64_t>(std::min(i, j)) << 32) | std::max(i, j);
}

std::string region_label(const TriangleMesh& mesh, int region) {
    return mesh.region.empty() ? std::string("the surface") : fmt::format("region {}", region);
}

void check_indices_and_values(const TriangleMesh& mesh, const std::string& name) {
    if (mesh.triangles.empty())
        throw GeometryError(fmt::format("mesh '{}' has no triangles", name));
    if (!mesh.region.empty() && mesh.region.size() != mesh.triangles.size())
        throw GeometryError(
            fmt::format("mesh '{}': region has {} entries, expected one per triangle ({}) or none",
                        name, mesh.region.size(), mesh.triangles.size()));
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
        if (!mesh.vertices[v].allFinite())
            throw GeometryError(fmt::format("mesh '{}': vertex {} is not finite: {}", name, v,
                                            format_point(mesh.vertices[v])));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (std::uint32_t index : mesh.triangles[t])
            if (index >= mesh.vertices.size())
                throw GeometryError(fmt::format(
                    "mesh '{}': triangle {} refers to vertex {}, but there are only {} vertices",
                    name, t, index, mesh.vertices.size()));
        if (!mesh.region.empty() && mesh.region[t] < 0)
            throw GeometryError(fmt::format("mesh '{}': triangle {} has negative region {}", name,
                                            t, mesh.region[t]));
    }
}

void check_not_degenerate(const TriangleMesh& mesh, const std::string& name) {
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const Vec3& a = mesh.vertices[tri[0]];
        const Vec3& b = mesh.vertices[tri[1]];
        const Vec3& c = mesh.vertices[tri[2]];
        const double longest =
            std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
        const double twice_area = (b - a).cross(c - a).norm();
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0] || longest == 0.0 ||
            twice_area <= 1e-12 * longest)
            throw GeometryError(fmt::format(
                "mesh '{}': triangle {} is degenerate (area {:.3g} m^2): vertices {} {} {}", name,
                t, 0.5 * twice_area, format_point(a), format_point(b), format_point(c)));
    }
}

void check_edges(const TriangleMesh& mesh, const std::string& name, int region) {
    std::unordered_map<std::uint64_t, EdgeUse> edges;
    edges.reserve(3 * mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        if (region_of(mesh, t) != region) continue;
        const auto& tri = mesh.triangles[t];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = tri[k];
            const std::uint32_t j = tri[(k + 1) % 3];
            EdgeUse& use = edges[edge_key(i, j)];
            const int count = use.forward + use.backward;
            if (count < 2) use.users[count] = static_cast<std::uint32_t>(t);
            (i < j ? use.forward : use.backward) += 1;
        }
    }

    // report the first offending edge in triangle order, closure before orientation (an open
    // or non-manifold edge also spoils the orientation count)
    auto for_each_edge = [&](auto&& check) {
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            if (region_of(mesh, t) != region) continue;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t i = mesh.triangles[t][k];
                const std::uint32_t j = mesh.triangles[t][(k + 1) % 3];
                check(i, j, edges.at(edge_key(i, j)));
            }
        }
    };
    for_each_edge([&](std::uint32_t i, std::uint32_t j, const EdgeUse& use) {
        const int count = use.forward + use.backward;
        if (count == 2) return;
        const std::string users =
            count == 1 ? fmt::format("triangle {}", use.users[0])
                       : fmt::format("triangles {}, {}, ...", use.users[0], use.users[1]);
        throw GeometryError(fmt::format(
            "mesh '{}' is not closed ({}): edge from vertex {} {} to vertex {} {} is used by {} "
            "triangle(s) ({}), a closed surface needs exactly 2",
            name, region_label(mesh, region), i, format_point(mesh.vertices[i]), j,
            format_point(mesh.vertices[j]), count, users));
    });
    for_each_edge([&](std::uint32_t i, std::uint32_t j, const EdgeUse& use) {
        if (use.forward == 1) return;
        throw GeometryError(fmt::format(
            "mesh '{}' is not consistently oriented ({}): edge from vertex {} {} to vertex {} {} "
            "is used twice in the same direction, by triangles {} and {}; one of them is flipped",
            name, region_label(mesh, region), i, format_point(mesh.vertices[i]), j,
            format_point(mesh.vertices[j]), use.users[0], use.users[1]));
    });
}

double region_volume(const TriangleMesh& mesh, int region, const Vec3& origin) {
    double six_volume = 0.0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        if (region_of(mesh, t) != region) continue;
        const auto& tri = mesh.triangles[t];
        const Vec3 a = mesh.vertices[tri[0]] - origin;
        const Vec3 b = mesh.vertices[tri[1]] - origin;
        const Vec3 c = mesh.vertices[tri[2]] - origin;
        six_volume += a.dot(b.cross(c));
    }
    return six_volume / 6.0;
}

}  // namespace

int region_count(const TriangleMesh& mesh) {
    if (mesh.triangles.empty()) return 0;
    if (mesh.region.empty()) return 1;
    return 1 + std::max(0, *std::max_element(mesh.region.begin(), mesh.region.end()));
}

TriangleMesh extract_region(const TriangleMesh& mesh, int region) {
    TriangleMesh out;
    std::vector<std::uint32_t> new_index(mesh.vertices.size(), UINT32_MAX);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        if (region_of(mesh, t) != region) continue;
        std::array<std::uint32_t, 3> tri{};
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = mesh.triangles[t][k];
            if (new_index[v] == UINT32_MAX) {
                new_index[v] = static_cast<std::uint32_t>(out.vertices.size());
                out.vertices.push_back(mesh.vertices[v]);
            }
            tri[k] = new_index[v];
        }
        out.triangles.push_back(tri);
    }
    return out;
}

double enclosed_volume(const TriangleMesh& mesh) {
    // origin at the box centre keeps the tetrahedra small and the sum accurate
    const Vec3 origin = bounding_box(mesh).centre();
    double volume = 0.0;
    for (int r = 0; r < region_count(mesh); ++r) volume += region_volume(mesh, r, origin);
    return volume;
}

Vec3 volume_centroid(const TriangleMesh& mesh) {
    const Vec3 origin = bounding_box(mesh).centre();
    double six_volume = 0.0;
    Vec3 moment = Vec3::Zero();
    for (const auto& tri : mesh.triangles) {
        const Vec3 a = mesh.vertices[tri[0]] - origin;
        const Vec3 b = mesh.vertices[tri[1]] - origin;
        const Vec3 c = mesh.vertices[tri[2]] - origin;
        const double six_tet = a.dot(b.cross(c));
        six_volume += six_tet;
        // centroid of tetrahedron (0, a, b, c) is (a + b + c) / 4
        moment += six_tet * (a + b + c) / 4.0;
    }
    if (six_volume == 0.0 || !std::isfinite(six_volume))
        throw GeometryError("volume_centroid: the mesh encloses no volume");
    return origin + moment / six_volume;
}

Vec3 area_normal(const TriangleMesh& mesh, std::size_t t) {
    const auto& tri = mesh.triangles[t];
    const Vec3& a = mesh.vertices[tri[0]];
    return (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
}

BoundingBox bounding_box(const TriangleMesh& mesh) {
    BoundingBox box;
    for (const Vec3& v : mesh.vertices) box.extend(v);
    return box;
}

void check_closed_and_oriented(const TriangleMesh& mesh, const std::string& name) {
    check_indices_and_values(mesh, name);
    check_not_degenerate(mesh, name);
    const Vec3 origin = bounding_box(mesh).centre();
    for (int r = 0; r < region_count(mesh); ++r) {
        check_edges(mesh, name, r);
        const double volume = region_volume(mesh, r, origin);
        if (!(volume > 0.0))
            throw GeometryError(fmt::format(
                "mesh '{}' is inside-out ({}): enclosed volume {:.6g} m^3 is not positive, so its "
                "normals point inward; reverse the vertex order of every triangle",
                name, region_label(mesh, r), volume));
    }
}

void merge(TriangleMesh& into, const TriangleMesh& other) {
    const auto offset = static_cast<std::uint32_t>(into.vertices.size());
    const std::size_t old_triangles = into.triangles.size();
    if (!into.region.empty() || !other.region.empty()) {
        into.region.resize(old_triangles, 0);
        if (other.region.empty())
            into.region.insert(into.region.end(), other.triangles.size(), 0);
        else
            into.region.insert(into.region.end(), other.region.begin(), other.region.end());
    }
    into.vertices.insert(into.vertices.end(), other.vertices.begin(), other.vertices.end());
    for (const auto& tri : other.triangles)
        into.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
}

void translate(TriangleMesh& mesh, const Vec3& offset) {
    for (Vec3& v : mesh.vertices) v += offset;
}

}  // namespace cargodyn::geometry
