// The FCC fill: a tank symmetric about its vertical planes gets a fill symmetric about them, also
// when a fill by mass ends inside a layer (the case that once put the demo's 10 t of granulate
// 27.5 mm off the centre plane and rolled the truck before it braked).
// Reference: symmetry. Tolerance: with no jitter, mirror-image sites are taken in pairs, so at
// most one site of the last layer is unpaired: |centre of gravity| <= (half the tank's extent) / N.
#include "cargodyn/cargo/lattice_fill.hpp"
#include "cargodyn/geometry/tank_builders.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

namespace cargodyn::cargo {
namespace {

double sphere_mass(const FillSpec& spec) {
    return spec.density * 4.0 / 3.0 * std::numbers::pi * std::pow(spec.radius, 3);
}

/// Number of sites per distinct height of a full fill (all sites), lowest first.
std::vector<std::size_t> layer_sizes(const geometry::TriangleMesh& tank, FillSpec spec) {
    spec.fill_fraction = 1.0;
    spec.mass.reset();
    spec.jitter = 0.0;
    std::map<long long, std::size_t> layers;
    const auto set = fill_lattice(tank, spec);
    for (const Vec3& p : set.x) ++layers[std::llround(p.z() * 1e9)];
    std::vector<std::size_t> sizes;
    for (const auto& [z, n] : layers) sizes.push_back(n);
    return sizes;
}

Vec3 centre(const particles::ParticleSet& set) {
    Vec3 sum = Vec3::Zero();
    for (const Vec3& p : set.x) sum += p;
    return sum / static_cast<double>(set.size());
}

/// Fill by mass to the first `full` layers and `share` of the next one (per compartment).
void expect_symmetric_partial_fill(const geometry::TriangleMesh& tank, int compartments, double half_width,
                                   double half_length) {
    FillSpec spec;
    spec.radius = 0.03;
    spec.jitter = 0.0;
    const auto sizes = layer_sizes(tank, spec);
    ASSERT_GT(sizes.size(), 4u);
    // per compartment: two full layers and 45 % of the third (an odd count, so one is unpaired)
    const std::size_t per_compartment = (sizes[0] + sizes[1]) / compartments + (sizes[2] / compartments) * 45 / 100;
    spec.mass = sphere_mass(spec) * static_cast<double>(per_compartment * compartments);
    const auto set = fill_lattice(tank, spec);
    ASSERT_EQ(set.size(), per_compartment * compartments);
    const Vec3 c = centre(set);
    const double n = static_cast<double>(set.size());
    EXPECT_LE(std::abs(c.y()), half_width / n) << "off the longitudinal centre plane";
    EXPECT_LE(std::abs(c.x()), half_length / n) << "off the transverse centre plane";

    // with the default jitter the offset stays at the noise of the jitter (2 % of a radius)
    spec.jitter = 0.02;
    const Vec3 jittered = centre(fill_lattice(tank, spec));
    EXPECT_LE(std::abs(jittered.y()), half_width / n + 0.02 * spec.radius);
    EXPECT_LE(std::abs(jittered.x()), half_length / n + 0.02 * spec.radius);
}

TEST(LatticeFill, AFillByMassIsSymmetricInABoxTank) {
    expect_symmetric_partial_fill(geometry::make_box_tank(1.2, 0.6, 0.5, 1, 0.02), 1, 0.3, 0.6);
}

TEST(LatticeFill, AFillByMassIsSymmetricInACylinderWithCompartments) {
    expect_symmetric_partial_fill(geometry::make_cylinder_tank(0.4, 1.5, 3, 0.02, 32), 3, 0.4, 0.75);
}

}  // namespace
}  // namespace cargodyn::cargo
