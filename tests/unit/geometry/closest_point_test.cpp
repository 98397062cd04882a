// Closest point on a triangle against brute-force sampling, and its feature classification.
// Reference: Ericson, Real-Time Collision Detection (2005), 5.1.5.
#include "cargodyn/geometry/closest_point.hpp"

#include <gtest/gtest.h>

#include <random>

namespace cargodyn::geometry {
namespace {

TEST(ClosestPointOnTriangle, MatchesBruteForceSampling) {
    // Oracle: the minimum distance over a dense barycentric sampling (step 1/400) of the
    // triangle. Tolerance: the sampling error, at most the sample spacing times the longest
    // edge (edges here < 4 m, so 1e-2 m), on the distance; the exact answer is never farther.
    constexpr int samples = 400;
    constexpr double tolerance = 4.0 / samples;
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        const Vec3 a(uniform(rng), uniform(rng), uniform(rng));
        const Vec3 b(uniform(rng), uniform(rng), uniform(rng));
        const Vec3 c(uniform(rng), uniform(rng), uniform(rng));
        const Vec3 p = 2.0 * Vec3(uniform(rng), uniform(rng), uniform(rng));
        const ClosestPoint result = closest_point_on_triangle(p, a, b, c);
        double best = INFINITY;
        for (int i = 0; i <= samples; ++i)
            for (int j = 0; i + j <= samples; ++j) {
                const double u = double(i) / samples, v = double(j) / samples;
                best = std::min(best, (p - (a + u * (b - a) + v * (c - a))).norm());
            }
        const double exact = (p - result.point).norm();
        EXPECT_LE(exact, best + 1e-12) << "trial " << trial;
        EXPECT_NEAR(exact, best, tolerance) << "trial " << trial;
    }
}

TEST(ClosestPointOnTriangle, ReportsTheVoronoiFeature) {
    // Exact cases on the unit right triangle in the z = 0 plane.
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    struct Case {
        Vec3 p;
        TriangleFeature feature;
        Vec3 point;
    };
    const Case cases[] = {
        {{0.2, 0.2, 1.0}, TriangleFeature::face, {0.2, 0.2, 0.0}},
        {{0.5, -1.0, 0.3}, TriangleFeature::edge0, {0.5, 0.0, 0.0}},
        {{1.0, 1.0, 0.0}, TriangleFeature::edge1, {0.5, 0.5, 0.0}},
        {{-1.0, 0.5, -2.0}, TriangleFeature::edge2, {0.0, 0.5, 0.0}},
        {{-1.0, -1.0, 0.5}, TriangleFeature::vertex0, {0.0, 0.0, 0.0}},
        {{2.0, -0.5, 0.0}, TriangleFeature::vertex1, {1.0, 0.0, 0.0}},
        {{-0.5, 2.0, 1.0}, TriangleFeature::vertex2, {0.0, 1.0, 0.0}},
    };
    for (const Case& k : cases) {
        const ClosestPoint r = closest_point_on_triangle(k.p, a, b, c);
        EXPECT_EQ(r.feature, k.feature) << k.p.transpose();
        EXPECT_LT((r.point - k.point).norm(), 1e-15) << k.p.transpose();
    }
}

TEST(ClosestPointOnTriangle, FeatureHoldsThePoint) {
    // The reported feature must contain the point: on its edge line or at its vertex
    // (tolerance 1e-12, round-off of unit-size coordinates).
    constexpr double tolerance = 1e-12;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (int trial = 0; trial < 2000; ++trial) {
        const Vec3 v[3] = {{uniform(rng), uniform(rng), uniform(rng)},
                           {uniform(rng), uniform(rng), uniform(rng)},
                           {uniform(rng), uniform(rng), uniform(rng)}};
        const Vec3 p = 2.0 * Vec3(uniform(rng), uniform(rng), uniform(rng));
        const ClosestPoint r = closest_point_on_triangle(p, v[0], v[1], v[2]);
        const int k = local_index(r.feature);
        if (is_vertex(r.feature)) {
            EXPECT_LT((r.point - v[k]).norm(), tolerance);
        } else if (is_edge(r.feature)) {
            const Vec3 e = v[(k + 1) % 3] - v[k];
            EXPECT_LT(e.cross(r.point - v[k]).norm() / e.norm(), tolerance);
        } else {
            // face: the offset from the point is along the normal
            const Vec3 n = (v[1] - v[0]).cross(v[2] - v[0]).normalized();
            EXPECT_LT(n.cross(p - r.point).norm(), tolerance);
        }
    }
}

}  // namespace
}  // namespace cargodyn::geometry
