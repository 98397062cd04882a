#include "cargodyn/setup/reduced_setup.hpp"

#include "cargodyn/cargo/granular_cargo_model.hpp"
#include "cargodyn/cargo/liquid_cargo_model.hpp"
#include "cargodyn/cargo/sloshing_theory.hpp"
#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/compartment.hpp"

#include <fmt/core.h>

#include <cmath>

namespace cargodyn::setup {

using scenario::Scenario;
using scenario::TankShape;

namespace {

const particles::ParticleSet& particles_of(const cargo::CargoModel& settled) {
    if (const auto* g = dynamic_cast<const cargo::GranularCargoModel*>(&settled)) return g->cargo().particles();
    if (const auto* l = dynamic_cast<const cargo::LiquidCargoModel*>(&settled)) return l->cargo().particles();
    throw SimulationError("reduced cargo: it is made from a settled particle cargo, and this " +
                          settled.kind() + " cargo has no particles");
}

/// The fill depth of a horizontal cylinder whose liquid's centre lies `below_axis` under it.
double depth_from_centre(double radius, double below_axis) {
    // the segment's centre sinks from the axis (full) to the bottom (empty) as the depth falls
    double low = 1e-9 * radius, high = 2.0 * radius * (1.0 - 1e-9);
    for (int k = 0; k < 100; ++k) {
        const double mid = 0.5 * (low + high);
        (cargo::circular_segment_centre_depth(radius, mid) > below_axis ? low : high) = mid;
    }
    return 0.5 * (low + high);
}

/// A compartment's geometry as the reduced models need it.
struct Section {
    double length, width, height, floor;  ///< interior extent and floor height [m, tank frame]
    Vec3 middle;                          ///< centre of the interior bounds (the cylinder's axis)
};

std::vector<Section> sections(const cargo::CargoModel& settled) {
    std::vector<Section> out;
    for (const auto& c : geometry::compartments(*settled.tank())) {
        const Vec3 size = c.max - c.min;
        out.push_back({size.x(), size.y(), size.z(), c.min.z(), 0.5 * (c.min + c.max)});
    }
    return out;
}

/// The fill depth of a compartment from its liquid's or bed's settled centre.
double fill_depth(const Scenario& s, const Section& section, const CompartmentShare& share) {
    if (s.tank.shape == TankShape::cylinder)
        return depth_from_centre(s.tank.radius, section.middle.z() - share.centre.z());
    return 2.0 * (share.centre.z() - section.floor);
}

std::vector<cargo::SloshMode> with_damping(std::vector<cargo::SloshMode> modes, double zeta) {
    for (auto& m : modes) m.damping_ratio = zeta;
    return modes;
}

}  // namespace

std::vector<CompartmentShare> compartment_shares(const cargo::CargoModel& settled) {
    const particles::ParticleSet& set = particles_of(settled);
    const auto parts = geometry::compartments(*settled.tank());
    std::vector<CompartmentShare> shares(parts.size());
    for (std::size_t i = 0; i < set.size(); ++i) {
        // the compartment whose extent along x holds the particle (the nearest one if none)
        std::size_t best = 0;
        double best_gap = 1e300;
        for (std::size_t k = 0; k < parts.size(); ++k) {
            const double gap = std::max({parts[k].min.x() - set.x[i].x(), set.x[i].x() - parts[k].max.x(), 0.0});
            if (gap < best_gap) best = k, best_gap = gap;
        }
        shares[best].mass += set.mass[i];
        shares[best].centre += set.mass[i] * set.x[i];
    }
    for (auto& s : shares)
        if (s.mass > 0.0) s.centre /= s.mass;
    return shares;
}

std::vector<cargo::SloshCompartment> slosh_compartments(const Scenario& s, const cargo::CargoModel& settled,
                                                        bool extrapolate) {
    const auto shares = compartment_shares(settled);
    const auto geometry = sections(settled);
    const auto& r = s.cargo.reduced;
    const double g = standard_gravity;
    std::vector<cargo::SloshCompartment> out;
    for (std::size_t k = 0; k < shares.size(); ++k) {
        cargo::SloshCompartment c;
        c.centre = shares[k].centre;
        c.mass = shares[k].mass;
        if (c.mass <= 0.0) continue;
        const scenario::FittedCompartment* fitted = k < r.fitted.size() ? &r.fitted[k] : nullptr;
        const bool fitted_along = fitted && !fitted->along.empty();
        const bool fitted_across = fitted && !fitted->across.empty();
        if (fitted_along) c.along = fitted->along;
        if (fitted_across) c.across = fitted->across;
        c.source = fitted_along && fitted_across ? "fitted" : fitted_along || fitted_across ? "fitted and theory" : "theory";
        if (r.parameters && (fitted_along || fitted_across)) c.source += ": " + r.parameters->string();
        if (fitted_along && fitted_across) {
            out.push_back(std::move(c));
            continue;
        }
        const Section& sec = geometry[k];
        const double depth = fill_depth(s, sec, shares[k]);
        switch (s.tank.shape) {
            case TankShape::box:
                if (!fitted_along)
                    c.along = with_damping(cargo::rectangular_tank_modes(sec.length, depth, c.mass, r.modes, g),
                                           r.damping_ratio);
                if (!fitted_across)
                    c.across = with_damping(cargo::rectangular_tank_modes(sec.width, depth, c.mass, r.modes, g),
                                            r.damping_ratio);
                break;
            case TankShape::cylinder:
                if (!fitted_along)
                    c.along = with_damping(cargo::circular_cylinder_longitudinal_modes(
                                               s.tank.radius, sec.length, depth, c.mass, r.modes, g),
                                           r.damping_ratio);
                if (!fitted_across)
                    c.across = with_damping({cargo::circular_cylinder_transverse_mode(s.tank.radius, depth, c.mass, g, extrapolate)},
                                            r.damping_ratio);
                break;
            case TankShape::stl:
                if (extrapolate) {  // a fit's start only: the rectangle of the compartment's bounds
                    if (!fitted_along)
                        c.along = cargo::rectangular_tank_modes(sec.length, depth, c.mass, r.modes, g);
                    if (!fitted_across)
                        c.across = cargo::rectangular_tank_modes(sec.width, depth, c.mass, r.modes, g);
                    break;
                }
                throw ScenarioError(fmt::format(
                    "{}: [cargo.reduced] an STL tank has no sloshing theory; compartment {} needs its modes "
                    "along and across from a fitted file ('parameters', made by cargodyn fit-reduced)",
                    s.file.string(), k + 1));
        }
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<cargo::HeapCompartment> heap_compartments(const Scenario& s, const cargo::CargoModel& settled) {
    if (s.tank.shape == TankShape::stl)
        throw ScenarioError(fmt::format("{}: [cargo] model = \"reduced\" with granulate needs a box or a "
                                        "cylinder tank (the bed's shift is computed from its section)",
                                        s.file.string()));
    const auto shares = compartment_shares(settled);
    const auto geometry = sections(settled);
    std::vector<cargo::HeapCompartment> out;
    for (std::size_t k = 0; k < shares.size(); ++k) {
        if (shares[k].mass <= 0.0) continue;
        const Section& sec = geometry[k];
        cargo::HeapCompartment c;
        c.centre = shares[k].centre;
        c.mass = shares[k].mass;
        c.length = sec.length;
        if (s.tank.shape == TankShape::cylinder) {
            c.section = cargo::HeapSection::circle;
            c.width = c.height = 2.0 * s.tank.radius;
        } else {
            c.width = sec.width;
            c.height = sec.height;
        }
        c.depth = fill_depth(s, sec, shares[k]);
        c.surface_height = s.tank.shape == TankShape::cylinder
                               ? c.depth - s.tank.radius + cargo::circular_segment_centre_depth(s.tank.radius, c.depth)
                               : 0.5 * c.depth;
        out.push_back(c);
    }
    return out;
}

std::unique_ptr<cargo::CargoModel> make_reduced_model(const Scenario& s, const cargo::CargoModel& settled) {
    if (s.cargo.settles_as == scenario::CargoModelKind::liquid)
    {
        const cargo::CargoProperties twin = settled.properties();
        const auto& r = s.cargo.reduced;
        const Vec3 change = Vec3(r.roll_inertia_factor - 1.0, r.pitch_inertia_factor - 1.0, r.yaw_inertia_factor - 1.0)
                                .cwiseProduct(twin.inertia.diagonal());
        return std::make_unique<cargo::ReducedLiquidModel>(twin, slosh_compartments(s, settled), *settled.tank(),
                                                           Vec3(0.0, 0.0, -standard_gravity), change);
    }
    return std::make_unique<cargo::ReducedGranularModel>(settled.properties(), heap_compartments(s, settled),
                                                         s.cargo.reduced.heap, *settled.tank());
}

}  // namespace cargodyn::setup
