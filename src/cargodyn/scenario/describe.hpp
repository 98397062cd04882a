// A short human summary of a loaded scenario, printed by `cargodyn check`.
#pragma once

#include "cargodyn/scenario/scenario.hpp"

#include <string>

namespace cargodyn::scenario {

/// Several lines, one per table ("tank      box 1 x 0.5 x 0.5 m, 1 compartment"), each ending
/// in a newline; values in SI units, the roll amplitude in degrees.
std::string describe(const Scenario& scenario);

/// Rough particle count: for a granular cargo the filled volume times a random-packing fraction
/// of 0.6 over the sphere volume, for a liquid the filled volume over dx^3; 0 when it cannot be
/// estimated (STL tank with a fill fraction).
double estimated_particle_count(const Scenario& scenario);

}  // namespace cargodyn::scenario
