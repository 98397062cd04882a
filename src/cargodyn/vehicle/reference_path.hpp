// Reference paths for the driver: a straight line and the ISO 3888-1 double lane change, with
// the gated lanes (cone lines) whose widths follow from the vehicle width.
// Reference: ISO 3888-1:1999 section lengths and lane widths as tabulated in
// shared/reference/validation-data.md sec. 2d (Chrono demo_VEH_HMMWV_DoubleLaneChange).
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

/// Lateral position y(x) of the path centre line: knots joined by half-cosine blends, so the
/// slope is continuous and zero at every knot.
class ReferencePath {
public:
    /// Straight along the world x axis at y = 0.
    static ReferencePath straight(double length);

    /// ISO 3888-1 double lane change to the left, starting at x = start. Lane widths 1.1 b +
    /// 0.25, 1.2 b + 0.25 and 1.3 b + 0.25 (b = vehicle width); sections 15, 30, 25, 25, 30 m
    /// (the exit lane includes the standard's last 15 m). The left cone lines of the entry and
    /// offset lanes are lane_offset apart (3.5 m in the standard).
    static ReferencePath iso3888_1(double vehicle_width, double start, double lane_offset = 3.5);

    double lateral_position(double x) const;  ///< y of the centre line [m]
    double slope(double x) const;             ///< dy/dx [-]
    double end() const { return end_; }       ///< x where the manoeuvre is complete [m]
    const std::vector<GatedLane>& lanes() const { return lanes_; }

private:
    std::vector<std::array<double, 2>> knots_;  // (x, y), x increasing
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
