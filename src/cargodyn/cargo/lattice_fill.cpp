#include "cargodyn/cargo/lattice_fill.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/mesh_contact_grid.hpp"
#include "cargodyn/geometry/point_in_mesh.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <tuple>

namespace cargodyn::cargo {

namespace {

/// FCC lattice sites inside `part`, at least one radius (plus gap) from its walls, lowest first
/// and, within a layer, nearest the compartment's vertical centre line first.
std::vector<Vec3> lattice_sites(const geometry::TriangleMesh& part, const FillSpec& spec) {
    const double d = 2.0 * spec.radius * (1.0 + spec.gap);  // nearest-neighbour distance
    const double a = std::sqrt(2.0) * d;                     // cubic lattice constant
    Vec3 lo = Vec3::Constant(1e300), hi = -lo;
    for (const auto& t : part.triangles)
        for (auto k : t) lo = lo.cwiseMin(part.vertices[k]), hi = hi.cwiseMax(part.vertices[k]);
    const geometry::MeshContactGrid walls(part, spec.radius * (1.0 + spec.gap));
    const geometry::PointInMesh interior(part);
    const double clearance = spec.radius * (1.0 + spec.gap);
    const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    // anchor a lattice point on the compartment's centroid in x and y: FCC is mirror-symmetric
    // about any lattice point, so a symmetric compartment gets a symmetric fill (no spurious
    // moment about the tank centre)
    const Vec3 centre = geometry::volume_centroid(part);
    const Vec3 origin(centre.x(), centre.y(), lo.z() + clearance);
    const auto cells = [&](double from, double to) {
        return static_cast<int>(std::ceil((to - from) / a)) + 1;
    };
    const int ix0 = -cells(lo.x(), origin.x()), ix1 = cells(origin.x(), hi.x());
    const int iy0 = -cells(lo.y(), origin.y()), iy1 = cells(origin.y(), hi.y());
    const int iz1 = cells(origin.z(), hi.z());
    std::vector<Vec3> sites;
    for (int k = 0; k <= iz1; ++k)
        for (int j = iy0; j <= iy1; ++j)
            for (int i = ix0; i <= ix1; ++i)
                for (const Vec3& b : basis) {
                    const Vec3 p = origin + a * (Vec3(i, j, k) + b);
                    if ((p.array() < lo.array() + clearance).any() ||
                        (p.array() > hi.array() - clearance).any())
                        continue;
                    if (!interior.contains(p)) continue;
                    geometry::WallContact c[8];
                    if (walls.find_contacts(p, clearance, c, 8) > 0) continue;
                    sites.push_back(p);
                }
    // lowest layer first; inside a layer from the compartment's vertical centre line outwards,
    // mirror images next to each other, so that a fill by mass that ends inside a layer still
    // has its centre of gravity on the compartment's planes of symmetry (the lattice order once
    // filled the last layer from -y, 27.5 mm off centre for the demo's 10 t). Distances are
    // compared in nanometres: mirrored sites differ in round-off only.
    const auto key = [&](const Vec3& p) {
        const auto nm = [](double v) { return std::llround(v * 1e9); };
        return std::tuple(nm(p.z()), nm(std::abs(p.y() - centre.y())), nm(std::abs(p.x() - centre.x())),
                          p.y() > centre.y(), p.x() > centre.x());
    };
    std::sort(sites.begin(), sites.end(), [&](const Vec3& p, const Vec3& q) { return key(p) < key(q); });
    return sites;
}

}  // namespace

particles::ParticleSet fill_lattice(const geometry::TriangleMesh& mesh, const FillSpec& spec) {
    const int compartments = geometry::region_count(mesh);
    const double particle_mass =
        spec.density * 4.0 / 3.0 * std::numbers::pi * std::pow(spec.radius, 3);
    std::mt19937_64 rng(spec.seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    particles::ParticleSet set;

    for (int r = 0; r < compartments; ++r) {
        const auto part = geometry::extract_region(mesh, r);
        const auto sites = lattice_sites(part, spec);
        if (sites.empty())
            throw GeometryError(fmt::format(
                "compartment {} is too small for spheres of radius {} m: no lattice site fits",
                r, spec.radius));
        std::size_t take = sites.size();
        if (spec.fill_fraction) {
            double zmin = 1e300, zmax = -1e300;
            for (const auto& t : part.triangles)
                for (auto k : t) zmin = std::min(zmin, part.vertices[k].z()), zmax = std::max(zmax, part.vertices[k].z());
            const double level = zmin + *spec.fill_fraction * (zmax - zmin);
            take = std::upper_bound(sites.begin(), sites.end(), level,
                                    [](double z, const Vec3& p) { return z < p.z(); }) -
                   sites.begin();
        } else if (spec.mass) {
            const auto wanted = static_cast<std::size_t>(
                std::llround(*spec.mass / compartments / particle_mass));
            if (wanted > sites.size())
                throw GeometryError(fmt::format(
                    "cargo mass {} kg does not fit: compartment {} holds at most {} spheres "
                    "({:.1f} kg) on the fill lattice",
                    *spec.mass, r, sites.size(), sites.size() * particle_mass));
            take = wanted;
        }
        for (std::size_t k = 0; k < take; ++k) {
            const Vec3 jitter(unit(rng), unit(rng), unit(rng));
            set.add(sites[k] + spec.jitter * spec.radius * jitter, spec.radius, spec.density);
        }
    }
    if (set.size() == 0)
        throw GeometryError("the fill produced no particles (fill fraction too small?)");
    return set;
}

}  // namespace cargodyn::cargo
