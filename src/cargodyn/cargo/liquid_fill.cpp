#include "cargodyn/cargo/liquid_fill.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/mesh_contact_grid.hpp"
#include "cargodyn/geometry/point_in_mesh.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

namespace cargodyn::cargo {

namespace {

/// Lattice sites of one compartment, grouped by layer from the floor up.
std::vector<std::vector<Vec3>> layers_of(const geometry::TriangleMesh& part, double dx) {
    const geometry::BoundingBox box = geometry::bounding_box(part);
    const geometry::PointInMesh interior(part);
    const double clearance = 0.5 * dx * (1.0 - 1e-6);
    const geometry::MeshContactGrid walls(part, clearance);
    int count[3];
    double start[3];
    for (int d = 0; d < 3; ++d) {
        const double extent = box.max[d] - box.min[d];
        count[d] = static_cast<int>(std::floor(extent / dx + 1e-9));
        // centred in x and y so a symmetric compartment gets a symmetric fill; on the floor in z
        start[d] = box.min[d] + (d < 2 ? 0.5 * (extent - count[d] * dx) : 0.0) + 0.5 * dx;
    }
    std::vector<std::vector<Vec3>> layers;
    for (int k = 0; k < count[2]; ++k) {
        std::vector<Vec3> layer;
        for (int j = 0; j < count[1]; ++j)
            for (int i = 0; i < count[0]; ++i) {
                const Vec3 p(start[0] + i * dx, start[1] + j * dx, start[2] + k * dx);
                if (!interior.contains(p)) continue;
                geometry::WallContact c[8];
                if (walls.find_contacts(p, clearance, c, 8) > 0) continue;
                layer.push_back(p);
            }
        layers.push_back(std::move(layer));
    }
    return layers;
}

}  // namespace

LiquidFill fill_liquid(const geometry::TriangleMesh& mesh, const sph::SphConfig& config,
                       const LiquidFillSpec& spec, double gravity) {
    config.validate();
    const double dx = config.spacing;
    const double m = config.particle_mass();
    const double range = 0.5 * sph::support_radius(
                                    sph::make_kernel(config.kernel, config.smoothing_length()));
    const sph::TaitEquation eos{config.density, config.speed_of_sound, config.gamma};
    if (!spec.depth && !spec.fill_fraction && !spec.mass)
        throw GeometryError("liquid fill: give a depth, a fill fraction or a mass");
    const int compartments = geometry::region_count(mesh);
    LiquidFill fill;

    for (int r = 0; r < compartments; ++r) {
        const auto part = geometry::extract_region(mesh, r);
        const auto box = geometry::bounding_box(part);
        const auto layers = layers_of(part, dx);

        // whole layers up to the level, or the count of layers whose mass is nearest the target
        std::size_t take = 0;
        if (spec.depth || spec.fill_fraction) {
            const double depth =
                spec.depth ? *spec.depth : *spec.fill_fraction * (box.max.z() - box.min.z());
            while (take < layers.size() && (take + 0.5) * dx < depth) ++take;
        } else {
            const double target = *spec.mass / compartments;
            double sum = 0.0;
            while (take < layers.size() && sum + 0.5 * m * layers[take].size() < target)
                sum += m * layers[take++].size();  // rho0 dx^3 per site: within 1 % of the mass
            if (sum < 0.5 * target && take == layers.size())
                throw GeometryError(fmt::format(
                    "liquid mass {} kg does not fit: compartment {} holds {:.1f} kg at dx = {} m",
                    *spec.mass, r, sum, dx));
        }
        std::size_t added = 0;
        const double surface = box.min.z() + static_cast<double>(take) * dx;
        for (std::size_t k = 0; k < take; ++k)
            for (const Vec3& p : layers[k]) {
                // every site holds the volume dx^3 at its hydrostatic density
                const double rho = eos.density(config.density * gravity * (surface - p.z()));
                fill.particles.add(p, range, config.density, static_cast<std::uint16_t>(r));
                fill.particles.mass.back() = rho * dx * dx * dx;
                fill.particles.inertia.back() = 0.0;
                fill.fluid.density.push_back(rho);
                ++added;
            }
        if (added == 0)
            throw GeometryError(fmt::format(
                "liquid fill: compartment {} gets no particle at spacing {} m (level too low or "
                "spacing too coarse)",
                r, dx));
        fill.surface_height.push_back(surface);
    }
    return fill;
}

}  // namespace cargodyn::cargo
