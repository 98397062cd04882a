#include "cargodyn/cargo/sloshing_theory.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/tilted_fill.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace cargodyn::cargo {

std::vector<SloshMode> rectangular_tank_modes(double length, double depth, double mass, int modes,
                                              double g) {
    using std::numbers::pi;
    std::vector<SloshMode> out;
    for (int n = 1; n <= modes; ++n) {
        const double odd = 2.0 * n - 1.0;
        const double k = odd * pi / length;
        const double t = std::tanh(k * depth);
        SloshMode m;
        m.frequency = std::sqrt(g * k * t);
        m.mass = mass * 8.0 * t / (odd * odd * odd * pi * pi * pi * depth / length);
        m.height = 0.5 * depth - 2.0 / k * std::tanh(0.5 * k * depth);
        out.push_back(m);
    }
    return out;
}

namespace {

// Ritz values of the first transverse mode of a half-full ... 80 %-deep horizontal cylinder
// (Budiansky 1960; McIver 1989), as the issue and shared/reference list them
constexpr std::array<double, 7> depth_ratios{0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
constexpr std::array<double, 7> frequency_parameters{1.0970, 1.1627, 1.2461, 1.3557,
                                                     1.5075, 1.7346, 2.1238};  // w^2 R / g
constexpr std::array<double, 7> mass_fractions{0.836, 0.750, 0.661, 0.569, 0.473, 0.371, 0.261};

double interpolate_table(const std::array<double, 7>& values, double ratio) {
    const double position = (ratio - depth_ratios[0]) / 0.1;
    const int k = std::clamp(static_cast<int>(std::floor(position)), 0, 5);
    const double w = position - k;
    return (1.0 - w) * values[k] + w * values[k + 1];
}

}  // namespace

double circular_segment_centre_depth(double radius, double depth) {
    // a segment of depth h has the central angle phi with h = R (1 - cos(phi / 2))
    const double phi = 2.0 * std::acos(std::clamp(1.0 - depth / radius, -1.0, 1.0));
    return geometry::circular_segment_centroid_distance(radius, phi);
}

double circular_fill_depth(double radius, double fill) {
    const double phi = geometry::circular_segment_angle(fill);
    return radius * (1.0 - std::cos(0.5 * phi));
}

SloshMode circular_cylinder_transverse_mode(double radius, double depth, double mass, double g,
                                            bool extrapolate) {
    const double ratio = depth / (2.0 * radius);
    if (!extrapolate && (ratio < depth_ratios.front() - 1e-9 || ratio > depth_ratios.back() + 1e-9))
        throw ScenarioError(fmt::format(
            "reduced liquid: the cylinder's transverse mode is tabulated for fill depths h/D = 0.2 ... "
            "0.8, this compartment's is {:.3f}; fit the model from a particle run (cargodyn fit-reduced)",
            ratio));
    const double r = extrapolate ? std::clamp(ratio, 0.05, 0.95) : std::clamp(ratio, depth_ratios.front(), depth_ratios.back());
    SloshMode m;
    m.frequency = std::sqrt(interpolate_table(frequency_parameters, r) * g / radius);
    m.mass = interpolate_table(mass_fractions, r) * mass;
    // the pendulum hangs from the axis, which is this far above the liquid's centre
    const double axis_above_centre = circular_segment_centre_depth(radius, depth);
    m.height = axis_above_centre - g / (m.frequency * m.frequency);
    return m;
}

std::vector<SloshMode> circular_cylinder_longitudinal_modes(double radius, double length, double depth,
                                                            double mass, int modes, double g) {
    const double phi = 2.0 * std::acos(std::clamp(1.0 - depth / radius, -1.0, 1.0));
    const double area = 0.5 * radius * radius * (phi - std::sin(phi));
    const double surface_width = 2.0 * radius * std::sin(0.5 * phi);
    const double equivalent_depth = area / surface_width;
    auto out = rectangular_tank_modes(length, equivalent_depth, mass, modes, g);
    // the equivalent rectangle's centre lies h_e / 2 below the free surface
    const double surface_above_centre =
        depth - radius + circular_segment_centre_depth(radius, depth);
    for (auto& m : out) m.height += surface_above_centre - 0.5 * equivalent_depth;
    return out;
}

}  // namespace cargodyn::cargo
