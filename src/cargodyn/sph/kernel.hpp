// The SPH kernels a scenario can name (`kernel = "..."` in [cargo.liquid]). To add a kernel:
// write its header (value, derivative, gradient_factor, gradient, support_radius member) and add
// it to this list; nothing else changes. Reference: docs/models/sph.md, "Kernels".
#pragma once

#include "cargodyn/sph/cubic_spline.hpp"
#include "cargodyn/sph/wendland_c2.hpp"

#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace cargodyn::sph {

/// One kernel per run; the pair loops are compiled per alternative (std::visit once per stage).
using Kernel = std::variant<WendlandC2, CubicSpline>;

/// The keywords of the alternatives of Kernel, in list order.
std::vector<std::string_view> kernel_keywords();

/// The kernel whose keyword matches, with smoothing length h [m]. Throws SimulationError for an
/// unknown keyword (the message lists the known ones) or a non-positive h.
Kernel make_kernel(std::string_view keyword, double smoothing_length);

/// Support radius of whichever kernel it is [m].
inline double support_radius(const Kernel& kernel) {
    return std::visit([](const auto& k) { return k.support_radius; }, kernel);
}

}  // namespace cargodyn::sph
