// Box and cylinder tank builders. Reference: docs/models/tank_geometry.md; the cylinder keeps
// the circle's cross-sectional area (regular polygon area n R^2 sin(2 pi / n) / 2).
#include "cargodyn/geometry/tank_builders.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace cargodyn::geometry {
namespace {

/// Interior length of one compartment [m] after checking the common arguments.
double compartment_length(const char* builder, double length, int compartments,
                          double baffle_thickness) {
    if (!(length > 0.0) || !std::isfinite(length))
        throw GeometryError(fmt::format("{}: length must be positive, got {} m", builder, length));
    if (compartments < 1)
        throw GeometryError(
            fmt::format("{}: compartments must be at least 1, got {}", builder, compartments));
    if (!(baffle_thickness >= 0.0) || !std::isfinite(baffle_thickness))
        throw GeometryError(
            fmt::format("{}: baffle_thickness must be >= 0, got {} m", builder, baffle_thickness));
    const double interior = (length - (compartments - 1) * baffle_thickness) / compartments;
    if (!(interior > 0.0))
        throw GeometryError(fmt::format(
            "{}: {} baffles of {} m leave no room in a {} m tank (interior length {} m)", builder,
            compartments - 1, baffle_thickness, length, interior));
    return interior;
}

/// Start x of compartment k [m].
double compartment_start(double length, double interior, double baffle_thickness, int k) {
    return -0.5 * length + k * (interior + baffle_thickness);
}

void add_box(TriangleMesh& mesh, const Vec3& lo, const Vec3& hi, int region) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    // corner index bit 0 -> x, bit 1 -> y, bit 2 -> z
    for (int i = 0; i < 8; ++i)
        mesh.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                                   (i & 4) ? hi.z() : lo.z());
    // two triangles per face, counter-clockwise seen from outside
    static constexpr std::uint32_t faces[6][4] = {
        {0, 4, 6, 2},  // -x
        {1, 3, 7, 5},  // +x
        {0, 1, 5, 4},  // -y
        {2, 6, 7, 3},  // +y
        {0, 2, 3, 1},  // -z
        {4, 5, 7, 6},  // +z
    };
    for (const auto& q : faces) {
        mesh.triangles.push_back({base + q[0], base + q[1], base + q[2]});
        mesh.triangles.push_back({base + q[0], base + q[2], base + q[3]});
        mesh.region.push_back(region);
        mesh.region.push_back(region);
    }
}

void add_cylinder(TriangleMesh& mesh, double circumradius, int segments, double x0, double x1,
                  int region) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    const auto n = static_cast<std::uint32_t>(segments);

    // rings at x0 (indices base .. base+n-1) and x1 (base+n .. base+2n-1), then the two axis
    // points; angles offset by half a segment so the bottom side is flat
    for (double x : {x0, x1})
        for (int k = 0; k < segments; ++k) {
            const double angle =
                2.0 * std::numbers::pi * (k + 0.5) / segments - 0.5 * std::numbers::pi;
            mesh.vertices.emplace_back(x, circumradius * std::cos(angle),
                                       circumradius * std::sin(angle));
        }
    const std::uint32_t centre0 = base + 2 * n;
    const std::uint32_t centre1 = centre0 + 1;
    mesh.vertices.emplace_back(x0, 0.0, 0.0);
    mesh.vertices.emplace_back(x1, 0.0, 0.0);

    // angle grows counter-clockwise seen from +x, so the +x cap runs k -> k+1, the -x cap
    // k+1 -> k and the shell quad (k at x0, k+1 at x0, k+1 at x1, k at x1) faces outward
    for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t next = (k + 1) % n;
        const std::uint32_t a0 = base + k, b0 = base + next;
        const std::uint32_t a1 = base + n + k, b1 = base + n + next;
        mesh.triangles.push_back({a0, b0, b1});
        mesh.triangles.push_back({a0, b1, a1});
        mesh.triangles.push_back({centre0, b0, a0});
        mesh.triangles.push_back({centre1, a1, b1});
        for (int i = 0; i < 4; ++i) mesh.region.push_back(region);
    }
}

}  // namespace

TriangleMesh make_box_tank(double length, double width, double height, int compartments,
                           double baffle_thickness) {
    const double interior =
        compartment_length("make_box_tank", length, compartments, baffle_thickness);
    if (!(width > 0.0) || !(height > 0.0) || !std::isfinite(width) || !std::isfinite(height))
        throw GeometryError(fmt::format(
            "make_box_tank: width and height must be positive, got {} m and {} m", width, height));

    TriangleMesh mesh;
    for (int k = 0; k < compartments; ++k) {
        const double x0 = compartment_start(length, interior, baffle_thickness, k);
        add_box(mesh, Vec3(x0, -0.5 * width, -0.5 * height),
                Vec3(x0 + interior, 0.5 * width, 0.5 * height), k);
    }
    return mesh;
}

double equal_area_circumradius(double radius, int segments) {
    // n R^2 sin(2 pi / n) / 2 = pi r^2
    const double n = segments;
    return radius * std::sqrt(2.0 * std::numbers::pi / (n * std::sin(2.0 * std::numbers::pi / n)));
}

TriangleMesh make_cylinder_tank(double radius, double length, int compartments,
                                double baffle_thickness, int segments) {
    const double interior =
        compartment_length("make_cylinder_tank", length, compartments, baffle_thickness);
    if (!(radius > 0.0) || !std::isfinite(radius))
        throw GeometryError(
            fmt::format("make_cylinder_tank: radius must be positive, got {} m", radius));
    if (segments < 3)
        throw GeometryError(
            fmt::format("make_cylinder_tank: segments must be at least 3, got {}", segments));

    const double circumradius = equal_area_circumradius(radius, segments);
    TriangleMesh mesh;
    for (int k = 0; k < compartments; ++k) {
        const double x0 = compartment_start(length, interior, baffle_thickness, k);
        add_cylinder(mesh, circumradius, segments, x0, x0 + interior, k);
    }
    return mesh;
}

}  // namespace cargodyn::geometry
