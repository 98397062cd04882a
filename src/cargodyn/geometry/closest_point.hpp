// Closest point on a triangle to a point, with the Voronoi feature (face, edge, vertex) that holds
// it: the primitive of wall contact. Reference: C. Ericson, Real-Time Collision Detection (2005),
// section 5.1.5, ClosestPtPointTriangle; header-only so the contact loop can inline it.
#pragma once

#include "cargodyn/core/types.hpp"

#include <cstdint>

namespace cargodyn::geometry {

/// Feature of a triangle (a, b, c) that holds a closest point. Edge k joins corner k to corner
/// k+1 (mod 3): edge0 = ab, edge1 = bc, edge2 = ca.
enum class TriangleFeature : std::uint8_t { face, edge0, edge1, edge2, vertex0, vertex1, vertex2 };

/// True for edge0, edge1 and edge2.
constexpr bool is_edge(TriangleFeature f) {
    return f == TriangleFeature::edge0 || f == TriangleFeature::edge1 ||
           f == TriangleFeature::edge2;
}
/// True for vertex0, vertex1 and vertex2.
constexpr bool is_vertex(TriangleFeature f) {
    return f == TriangleFeature::vertex0 || f == TriangleFeature::vertex1 ||
           f == TriangleFeature::vertex2;
}
/// Local index 0..2 of an edge or vertex feature (0 for the face).
constexpr int local_index(TriangleFeature f) {
    switch (f) {
        case TriangleFeature::edge1:
        case TriangleFeature::vertex1:
            return 1;
        case TriangleFeature::edge2:
        case TriangleFeature::vertex2:
            return 2;
        default:
            return 0;
    }
}

/// Closest point and the feature that holds it.
struct ClosestPoint {
    Vec3 point;               ///< closest point on the triangle [m]
    TriangleFeature feature;  ///< face interior, edge or vertex holding point
};

/// Closest point on triangle (a, b, c) to p, Ericson 2005, 5.1.5. The triangle must not be
/// degenerate (the edge divisions assume nonzero edge lengths). Boundaries between regions are
/// given to the lower-dimensional feature (a point exactly on an edge reports the edge).
inline ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                              const Vec3& c) {
    const Vec3 ab = b - a;
    const Vec3 ac = c - a;

    // vertex region of a
    const Vec3 ap = p - a;
    const double d1 = ab.dot(ap);
    const double d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleFeature::vertex0};

    // vertex region of b
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp);
    const double d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) return {b, TriangleFeature::vertex1};

    // edge region of ab
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        const double v = d1 / (d1 - d3);
        return {a + v * ab, TriangleFeature::edge0};
    }

    // vertex region of c
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp);
    const double d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) return {c, TriangleFeature::vertex2};

    // edge region of ca
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        const double w = d2 / (d2 - d6);
        return {a + w * ac, TriangleFeature::edge2};
    }

    // edge region of bc
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {b + w * (c - b), TriangleFeature::edge1};
    }

    // face region: barycentric coordinates (u, v, w) = (va, vb, vc) / (va + vb + vc)
    const double denominator = 1.0 / (va + vb + vc);
    const double v = vb * denominator;
    const double w = vc * denominator;
    return {a + v * ab + w * ac, TriangleFeature::face};
}

}  // namespace cargodyn::geometry
