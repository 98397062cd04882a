// extract_free_surface: the surface of a block of particles on a cubic lattice is the block's
// own boundary (the lattice cells, dx/2 beyond the outer particle centres).
// Reference: the block's volume (n dx)^3 and its bounding box. Tolerances: 5 % in volume and
// dx/4 in each face position, the voxel size dx/2 and the rounding of the edges by the spheres.
#include "cargodyn/sph/free_surface.hpp"

#include "cargodyn/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cargodyn::sph {
namespace {

TEST(FreeSurface, BlockOfParticlesGivesItsOwnClosedOutwardSurface) {
    if (!free_surface_available()) GTEST_SKIP() << "built without OpenVDB";
    constexpr double dx = 0.01, volume_tolerance = 0.05, face_tolerance = 0.25 * dx;
    constexpr int n = 10;
    std::vector<Vec3> x;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) x.emplace_back((i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx);
    SurfaceOptions options;
    options.spacing = dx;
    const SurfaceMesh mesh = extract_free_surface(x, options);
    ASSERT_GT(mesh.triangles.size(), 100u);

    // signed volume by the divergence theorem: positive when the triangles face outwards
    double volume = 0.0;
    Vec3 lo = Vec3::Constant(1e300), hi = -lo;
    for (const auto& t : mesh.triangles)
        volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
    for (const Vec3& p : mesh.vertices) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const double block = std::pow(n * dx, 3);
    EXPECT_NEAR(volume, block, volume_tolerance * block);
    for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(lo[d], 0.0, face_tolerance) << "axis " << d;
        EXPECT_NEAR(hi[d], n * dx, face_tolerance) << "axis " << d;
    }
}

TEST(FreeSurface, RejectsASphereSmallerThanOneAndAHalfVoxels) {
    if (!free_surface_available()) GTEST_SKIP() << "built without OpenVDB";
    SurfaceOptions options;
    options.sphere_ratio = 0.5;
    const std::vector<Vec3> x{Vec3::Zero()};
    EXPECT_THROW(extract_free_surface(x, options), SimulationError);
}

}  // namespace
}  // namespace cargodyn::sph
