// Reference paths and the gate monitor (see reference_path.hpp).

#include "cargodyn/vehicle/reference_path.hpp"

#include "cargodyn/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

namespace cargodyn::vehicle {

namespace {

using Knot = std::array<double, 2>;

/// The first knot beyond x.
std::vector<Knot>::const_iterator knot_after(const std::vector<Knot>& knots, double x) {
    return std::upper_bound(knots.begin(), knots.end(), x, [](double v, const Knot& k) { return v < k[0]; });
}

/// The half-cosine blend between the knots around x: its rise, length and the fraction u of it
/// at x; none outside the knots.
struct Blend {
    double rise, length, u;
};
std::optional<Blend> blend_at(const std::vector<Knot>& knots, double x) {
    const auto it = knot_after(knots, x);
    if (it == knots.begin() || it == knots.end()) return std::nullopt;
    const Knot& a = *(it - 1);
    const Knot& b = *it;
    return Blend{b[1] - a[1], b[0] - a[0], (x - a[0]) / (b[0] - a[0])};
}

void require_y_of_x(const ReferencePath& path, const char* query) {
    if (path.is_circle())
        throw std::logic_error(std::string("ReferencePath::") + query +
                               " asked of a circle, which is not a function y(x): use deviation()");
}

}  // namespace

ReferencePath ReferencePath::straight(double length) {
    ReferencePath p;
    p.knots_ = {{-1e9, 0.0}, {1e9, 0.0}};
    p.end_ = length;
    return p;
}

ReferencePath ReferencePath::iso3888_1(double b, double start, double lane_offset) {
    ReferencePath p;
    const double entry_width = 1.1 * b + 0.25;
    const double offset_width = 1.2 * b + 0.25;
    const double exit_width = 1.3 * b + 0.25;
    // left cone lines lane_offset apart: offset-lane centre from the entry-lane centre
    const double offset_centre = 0.5 * entry_width + lane_offset - 0.5 * offset_width;
    const double x1 = start + 15.0, x2 = x1 + 30.0, x3 = x2 + 25.0, x4 = x3 + 25.0, x5 = x4 + 30.0;
    p.knots_ = {{-1e9, 0.0}, {x1, 0.0}, {x2, offset_centre}, {x3, offset_centre}, {x4, 0.0},
                {1e9, 0.0}};
    p.lanes_ = {{"entry", start, x1, 0.0, entry_width},
                {"offset", x2, x3, offset_centre, offset_width},
                {"exit", x4, x5, 0.0, exit_width}};
    p.end_ = x5;
    return p;
}

ReferencePath ReferencePath::circle(const Vec3& start, double radius) {
    if (!(radius > 0.0) || !std::isfinite(radius))
        throw ScenarioError("circle path: radius must be positive and finite [m], found " +
                            std::to_string(radius));
    ReferencePath p;
    p.circle_ = PathCircle{Vec3(start.x(), start.y() + radius, 0.0), radius};
    p.end_ = std::numeric_limits<double>::infinity();
    return p;
}

double ReferencePath::deviation(const Vec3& point) const {
    if (circle_) {
        // outside the circle the path lies to the left when driving counter-clockwise
        return std::hypot(point.x() - circle_->centre.x(), point.y() - circle_->centre.y()) -
               circle_->radius;
    }
    return lateral_position(point.x()) - point.y();
}

double ReferencePath::curvature_at(const Vec3& point) const {
    if (circle_) return 1.0 / circle_->radius;
    const double dy_dx = slope(point.x());
    return second_derivative(point.x()) / std::pow(1.0 + dy_dx * dy_dx, 1.5);
}

double ReferencePath::lateral_position(double x) const {
    require_y_of_x(*this, "lateral_position");
    const auto it = knot_after(knots_, x);
    if (it == knots_.begin()) return knots_.front()[1];
    if (it == knots_.end()) return knots_.back()[1];
    const Blend blend = *blend_at(knots_, x);
    return (it - 1)->at(1) + blend.rise * 0.5 * (1.0 - std::cos(std::numbers::pi * blend.u));
}

double ReferencePath::slope(double x) const {
    require_y_of_x(*this, "slope");
    const auto blend = blend_at(knots_, x);
    if (!blend) return 0.0;
    return blend->rise * 0.5 * std::numbers::pi / blend->length * std::sin(std::numbers::pi * blend->u);
}

double ReferencePath::second_derivative(double x) const {
    const auto blend = blend_at(knots_, x);
    if (!blend) return 0.0;
    const double wavenumber = std::numbers::pi / blend->length;
    return blend->rise * 0.5 * wavenumber * wavenumber * std::cos(std::numbers::pi * blend->u);
}

void GateMonitor::check(const std::array<Vec3, 4>& corners, double time) {
    for (std::size_t k = 0; k < lanes_.size(); ++k) {
        const GatedLane& lane = lanes_[k];
        for (const Vec3& c : corners) {
            if (c.x() < lane.start || c.x() > lane.end) continue;
            const double beyond = std::abs(c.y() - lane.centre) - 0.5 * lane.width;
            if (beyond > 0.0) {
                worst_ = std::max(worst_, beyond);
                if (!hit_[k]) hit_[k] = time;
            }
        }
    }
}

std::vector<std::string> GateMonitor::lanes_hit() const {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < lanes_.size(); ++k)
        if (hit_[k]) names.push_back(lanes_[k].name);
    return names;
}

}  // namespace cargodyn::vehicle
