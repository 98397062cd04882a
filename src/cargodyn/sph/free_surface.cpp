#include "cargodyn/sph/free_surface.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/core.h>

#ifdef CARGODYN_HAVE_OPENVDB
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetFilter.h>
#include <openvdb/tools/ParticlesToLevelSet.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <mutex>
#endif

namespace cargodyn::sph {

#ifdef CARGODYN_HAVE_OPENVDB

namespace {

/// The particle-list interface ParticlesToLevelSet reads (positions and one radius).
class ParticleList {
public:
    using PosType = openvdb::Vec3R;
    ParticleList(std::span<const Vec3> x, double radius) : x_(x), radius_(radius) {}
    std::size_t size() const { return x_.size(); }
    void getPos(std::size_t n, openvdb::Vec3R& p) const { p = {x_[n].x(), x_[n].y(), x_[n].z()}; }
    void getPosRad(std::size_t n, openvdb::Vec3R& p, openvdb::Real& r) const {
        getPos(n, p);
        r = radius_;
    }

private:
    std::span<const Vec3> x_;
    double radius_;
};

}  // namespace

bool free_surface_available() { return true; }

SurfaceMesh extract_free_surface(std::span<const Vec3> x, const SurfaceOptions& o) {
    if (!(o.spacing > 0.0) || !(o.voxel_ratio > 0.0) || !(o.sphere_ratio >= 1.5 * o.voxel_ratio))
        throw SimulationError(fmt::format(
            "free surface: spacing {} m, voxel ratio {}, sphere ratio {}: expected spacing > 0 "
            "and a sphere radius of at least 1.5 voxels",
            o.spacing, o.voxel_ratio, o.sphere_ratio));
    static std::once_flag initialised;
    std::call_once(initialised, [] { openvdb::initialize(); });
    SurfaceMesh mesh;
    if (x.empty()) return mesh;

    // particles -> narrow-band level set of the union of spheres of radius sphere_ratio dx
    const double voxel = o.voxel_ratio * o.spacing;
    auto grid = openvdb::createLevelSet<openvdb::FloatGrid>(voxel, 3.0);
    openvdb::tools::ParticlesToLevelSet<openvdb::FloatGrid> raster(*grid);
    raster.rasterizeSpheres(ParticleList(x, o.sphere_ratio * o.spacing));
    raster.finalize(true);

    // erode by offset_ratio dx back to the particles' cells (the top centre sits dx/2 below)
    if (o.offset_ratio != 0.0) {
        openvdb::tools::LevelSetFilter<openvdb::FloatGrid> filter(*grid);
        filter.offset(static_cast<float>(o.offset_ratio * o.spacing));
    }

    // level set -> quads and triangles at the zero crossing, quads split in two
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> triangles;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(*grid, points, triangles, quads, 0.0, 0.0);
    mesh.vertices.reserve(points.size());
    for (const auto& p : points) mesh.vertices.emplace_back(p.x(), p.y(), p.z());
    mesh.triangles.reserve(triangles.size() + 2 * quads.size());
    // OpenVDB winds its faces clockwise seen from outside; reverse them to face outwards
    for (const auto& t : triangles) mesh.triangles.push_back({t[2], t[1], t[0]});
    for (const auto& q : quads) {
        mesh.triangles.push_back({q[2], q[1], q[0]});
        mesh.triangles.push_back({q[3], q[2], q[0]});
    }
    return mesh;
}

#else

bool free_surface_available() { return false; }

SurfaceMesh extract_free_surface(std::span<const Vec3>, const SurfaceOptions&) {
    throw SimulationError(
        "free surface: this cargodyn was built without OpenVDB (install libopenvdb-dev with "
        "scripts/install-deps and reconfigure)");
}

#endif

}  // namespace cargodyn::sph
