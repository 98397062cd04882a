// Liquid in a tilted cross-section: the section clipped by the free surface (one half-plane),
// its level found by bisection on the area, which grows monotonically with the level.

#include "cargodyn/geometry/tilted_fill.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "cargodyn/core/error.hpp"

namespace cargodyn::geometry {

namespace {

using Polygon = std::vector<SectionPoint>;

void check_fill(const char* where, double fill) {
    if (!(fill > 0.0 && fill < 1.0))
        throw GeometryError(fmt::format("{}: fill must lie in (0, 1), got {}", where, fill));
}

/// Unit vector against gravity: the free surface is a line of constant p . up.
SectionPoint up_of(double theta) { return {-std::sin(theta), std::cos(theta)}; }

double height_along(const SectionPoint& p, const SectionPoint& up) {
    return p.y * up.y + p.z * up.z;
}

/// The part of a convex polygon below the level (Sutherland-Hodgman against one line).
Polygon clip_below(const Polygon& polygon, const SectionPoint& up, double level) {
    Polygon out;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
        const SectionPoint& a = polygon[k];
        const SectionPoint& b = polygon[(k + 1) % polygon.size()];
        const double da = height_along(a, up) - level, db = height_along(b, up) - level;
        if (da <= 0.0) out.push_back(a);
        if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
            const double t = da / (da - db);  // where the edge crosses the free surface
            out.push_back({a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)});
        }
    }
    return out;
}

/// Area and centroid of a simple polygon, counter-clockwise (shoelace formula).
struct AreaCentroid {
    double area = 0.0;
    SectionPoint centroid;
};

AreaCentroid area_centroid(const Polygon& polygon) {
    AreaCentroid r;
    double cy = 0.0, cz = 0.0;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
        const SectionPoint& a = polygon[k];
        const SectionPoint& b = polygon[(k + 1) % polygon.size()];
        const double cross = a.y * b.z - b.y * a.z;
        r.area += 0.5 * cross;
        cy += (a.y + b.y) * cross;
        cz += (a.z + b.z) * cross;
    }
    if (r.area > 0.0) r.centroid = {cy / (6.0 * r.area), cz / (6.0 * r.area)};
    return r;
}

}  // namespace

LiquidSection rectangle_liquid(double width, double height, double fill, double theta) {
    if (!(width > 0.0) || !(height > 0.0))
        throw GeometryError(fmt::format(
            "rectangle_liquid: width and height must be positive, got {} m and {} m", width, height));
    check_fill("rectangle_liquid", fill);
    if (!(std::abs(theta) < 0.5 * std::numbers::pi))
        throw GeometryError(
            fmt::format("rectangle_liquid: theta must lie in (-pi/2, pi/2), got {} rad", theta));

    const double w = 0.5 * width, h = 0.5 * height;
    const Polygon rectangle = {{-w, -h}, {w, -h}, {w, h}, {-w, h}};
    const SectionPoint up = up_of(theta);
    const double target = fill * width * height;

    // the level lies between the lowest and the highest corner
    double lo = height_along(rectangle[0], up), hi = lo;
    for (const SectionPoint& p : rectangle) {
        lo = std::min(lo, height_along(p, up));
        hi = std::max(hi, height_along(p, up));
    }
    for (int k = 0; k < 200 && hi - lo > 1e-16 * (w + h); ++k) {
        const double mid = 0.5 * (lo + hi);
        (area_centroid(clip_below(rectangle, up, mid)).area < target ? lo : hi) = mid;
    }
    LiquidSection r;
    r.surface_level = 0.5 * (lo + hi);
    r.centroid = area_centroid(clip_below(rectangle, up, r.surface_level)).centroid;
    return r;
}

double circular_segment_angle(double fill) {
    check_fill("circular_segment_angle", fill);
    // (phi - sin phi) / (2 pi) rises monotonically from 0 to 1 over (0, 2 pi)
    double lo = 0.0, hi = 2.0 * std::numbers::pi;
    for (int k = 0; k < 200 && hi - lo > 1e-16; ++k) {
        const double mid = 0.5 * (lo + hi);
        ((mid - std::sin(mid)) / (2.0 * std::numbers::pi) < fill ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double circular_segment_centroid_distance(double radius, double segment_angle) {
    const double s = std::sin(0.5 * segment_angle);
    return 4.0 * radius * s * s * s / (3.0 * (segment_angle - std::sin(segment_angle)));
}

LiquidSection circle_liquid(double radius, double fill, double theta) {
    if (!(radius > 0.0))
        throw GeometryError(fmt::format("circle_liquid: radius must be positive, got {} m", radius));
    const double phi = circular_segment_angle(fill);
    const double d = circular_segment_centroid_distance(radius, phi);
    LiquidSection r;
    r.centroid = {d * std::sin(theta), -d * std::cos(theta)};  // along gravity
    r.surface_level = -radius * std::cos(0.5 * phi);            // the chord, against gravity
    return r;
}

}  // namespace cargodyn::geometry
