// The packing of a granular bed: its solid fraction measured in the bed's interior, and a poured
// fill that reaches a stated solid fraction. How densely a bed is packed decides how it surges
// (issue 17: a dense bed hits the front wall with a peak, a loose one creeps), and real cargo's
// packing depends on how it was loaded. Reference: docs/models/packing.md.
#pragma once

#include "cargodyn/cargo/lattice_fill.hpp"
#include "cargodyn/cargo/particle_cargo.hpp"
#include "cargodyn/geometry/triangle_mesh.hpp"
#include "cargodyn/particles/particle_set.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace cargodyn::cargo {

struct PackingMeasure {
    double solid_fraction = 0.0;   ///< spheres' share of the interior sample [-]; 0 when it is empty
    double sampled_volume = 0.0;   ///< volume of the interior sample [m^3]
    std::size_t samples = 0;       ///< sample points in the interior
};

/// The solid fraction of the bed in `tank` away from its boundaries, where the packing is the
/// bulk's own: one sample point per cubic cell of edge `spacing` (at a seeded random place in
/// the cell: stratified sampling, unbiased whatever lattice the spheres stand on), kept when it
/// lies inside the tank, at least `margin` from every wall and `margin` below the bed's surface
/// above it (the highest sphere top of the surrounding columns); the solid fraction is the share
/// of kept points inside a sphere. Defaults: margin two diameters of the largest sphere,
/// spacing half the smallest radius (coarser where that would take over 4 million cells).
PackingMeasure measure_packing(const geometry::TriangleMesh& tank, const particles::ParticleSet& set,
                               double margin = 0.0, double spacing = 0.0);

/// A poured fill: spheres placed at random in each compartment, deposited under gravity with a
/// fill friction, in rounds while they do not all fit at once; the fill friction is tuned
/// (bisection on the measured solid fraction, which falls as the friction rises) until the
/// settled bed has the stated solid fraction.
struct PourSpec {
    double solid_fraction = 0.6;  ///< wanted in the bed's interior [-]
    double tolerance = 0.005;     ///< accepted |measured - wanted| [-]
    int max_attempts = 8;         ///< depositions tried
    double max_friction = 1.0;    ///< the friction bracket is [0, max_friction]
};

struct PourAttempt {
    double fill_friction = 0.0;
    double solid_fraction = 0.0;  ///< NaN: a bed this loose did not hold the spheres in the tank
};

struct PourResult {
    particles::ParticleSet particles;  ///< the deposited bed of the accepted attempt
    double solid_fraction = 0.0;
    double fill_friction = 0.0;
    std::vector<PourAttempt> attempts;
};

/// Spheres per compartment the poured fill places: `fill.mass` shared equally, or the bed that
/// fills `fill.fill_fraction` of each compartment's height at the wanted solid fraction.
std::vector<std::size_t> poured_counts(const geometry::TriangleMesh& tank, const FillSpec& fill,
                                       double solid_fraction);

/// One deposition: `counts` spheres per compartment placed at random, clear of each other and of
/// the walls, and settled with `settling` under the contact model of `config` with its pair
/// friction set to `fill_friction`; while some do not fit, the next round places them in the
/// room left above the settled bed. Throws GeometryError when a round places none.
/// `on_sample(t)` is settling's (progress, and the interrupt check that comes with it).
particles::ParticleSet pour(const geometry::TriangleMesh& tank, const FillSpec& fill,
                            const std::vector<std::size_t>& counts, dem::DemConfig config, double dt,
                            const SettlingParams& settling, double fill_friction,
                            const std::function<void(double)>& on_sample = {});

/// Pour `fill` into `tank` (tank frame, at rest) with the contact model of `config` (its pair
/// friction replaced by the fill friction while depositing), settling each round with
/// `settling`; each attempt's bed is then settled once more with the friction of `config`
/// (which releases what the fill friction held), and measured. Throws GeometryError when the
/// spheres do not fit and SimulationError when no friction in the bracket gives the stated
/// solid fraction (naming the range it reached). `on_attempt` reports each attempt's outcome,
/// `on_sample(a)` the attempts done so far, fractional, while settling.
PourResult pour_to_solid_fraction(const geometry::TriangleMesh& tank, const FillSpec& fill,
                                  const dem::DemConfig& config, double dt,
                                  const SettlingParams& settling, const PourSpec& spec,
                                  const std::function<void(const PourAttempt&)>& on_attempt = {},
                                  const std::function<void(double)>& on_sample = {});

}  // namespace cargodyn::cargo
