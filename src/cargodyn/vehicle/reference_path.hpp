// Reference paths for the driver: a straight line and the ISO 3888-1 double lane change, with
// the gated lanes (cone lines) whose widths follow from the vehicle width, and the circle of the
// ISO 14792 steady-state circular test.
// Reference: ISO 3888-1:1999 section lengths and lane widths as tabulated in
// shared/reference/validation-data.md sec. 2d (Chrono demo_VEH_HMMWV_DoubleLaneChange).
//
// Design note: a path is either a centre line y(x) (knots) or a circle, told apart by circle_.
// The driver asks only deviation() and curvature_at(), which take a world point, so a path that
// is not a function y(x) fits; lateral_position() and slope() remain for the y(x) paths and
// their monitors. A class hierarchy was not used: two shapes, and the y(x) arithmetic must stay
// exactly as it was (deviation() of a y(x) path is lateral_position(x) - y, bit for bit).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "cargodyn/core/types.hpp"

namespace cargodyn::vehicle {

/// A lane bounded by two cone lines; the vehicle body must stay inside while in [start, end].
struct GatedLane {
    std::string name;     ///< "entry", "offset", "exit"
    double start = 0.0;   ///< [m, world x]
    double end = 0.0;     ///< [m, world x]
    double centre = 0.0;  ///< lane centre line [m, world y]
    double width = 0.0;   ///< between the cone lines [m]
};

/// The circle of a circular path, driven counter-clockwise (turning left).
struct PathCircle {
    Vec3 centre;    ///< [m, world; z = 0]
    double radius;  ///< [m]
};

/// The path centre line: either y(x), knots joined by half-cosine blends so that the slope is
/// continuous and zero at every knot, or a circle.
class ReferencePath {
public:
    /// Straight along the world x axis at y = 0.
    static ReferencePath straight(double length);

    /// ISO 3888-1 double lane change to the left, starting at x = start. Lane widths 1.1 b +
    /// 0.25, 1.2 b + 0.25 and 1.3 b + 0.25 (b = vehicle width); sections 15, 30, 25, 25, 30 m
    /// (the exit lane includes the standard's last 15 m). The left cone lines of the entry and
    /// offset lanes are lane_offset apart (3.5 m in the standard).
    static ReferencePath iso3888_1(double vehicle_width, double start, double lane_offset = 3.5);

    /// ISO 14792 steady-state circle: through start (world; z ignored), tangent to +x there and
    /// turning left, so the centre is start + (0, radius); driven counter-clockwise. No gated
    /// lanes, and end() is infinite: the manoeuvre decides when it is over. Throws ScenarioError
    /// unless radius > 0.
    static ReferencePath circle(const Vec3& start, double radius);

    /// Signed lateral distance from point (world; z ignored) to the path, positive when the path
    /// lies to the left of the point for a vehicle driving along it [m]. y(x) paths:
    /// lateral_position(point.x()) - point.y(). Circle: |point - centre| - radius.
    double deviation(const Vec3& point) const;
    /// Curvature of the path beside point (world), positive turning left [1/m]: 1 / radius for
    /// the circle, y'' / (1 + y'^2)^(3/2) at x = point.x() for y(x) paths (it jumps at the
    /// knots of the half-cosine blends).
    double curvature_at(const Vec3& point) const;

    bool is_circle() const { return circle_.has_value(); }
    /// Centre and radius when is_circle(), otherwise empty.
    const std::optional<PathCircle>& circle_geometry() const { return circle_; }

    /// y of the centre line [m]; y(x) paths only (a circle throws std::logic_error).
    double lateral_position(double x) const;
    /// dy/dx [-]; y(x) paths only (a circle throws std::logic_error).
    double slope(double x) const;
    /// x where the manoeuvre is complete [m]; infinite for the circle.
    double end() const { return end_; }
    const std::vector<GatedLane>& lanes() const { return lanes_; }

private:
    /// d2y/dx2 of the y(x) centre line [1/m].
    double second_derivative(double x) const;

    std::vector<std::array<double, 2>> knots_;  // (x, y), x increasing; empty for the circle
    std::optional<PathCircle> circle_;
    std::vector<GatedLane> lanes_;
    double end_ = 0.0;
};

/// Watches the vehicle outline and records which gated lanes it left.
class GateMonitor {
public:
    explicit GateMonitor(const ReferencePath& path) : lanes_(path.lanes()), hit_(lanes_.size()) {}
    /// Check the corners of the body outline (world x, y) at time t [s].
    void check(const std::array<Vec3, 4>& corners, double time);
    /// Names of the lanes whose cone lines were crossed, in path order.
    std::vector<std::string> lanes_hit() const;
    /// Time of the first crossing of each lane, if any [s].
    const std::vector<std::optional<double>>& hit_times() const { return hit_; }
    /// Largest distance of a corner beyond a cone line so far [m] (0: never).
    double worst_excursion() const { return worst_; }

private:
    std::vector<GatedLane> lanes_;
    std::vector<std::optional<double>> hit_;
    double worst_ = 0.0;
};

}  // namespace cargodyn::vehicle
