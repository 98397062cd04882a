// Centre of gravity of a quasi-static liquid in a tank cross-section whose free surface stays
// normal to (apparent) gravity, exactly: the liquid is the section clipped by a straight line,
// and its centroid follows from the clipped polygon (rectangle) or the circular segment (circle).
// The reference for the lateral liquid shift in rollover and steady-turn checks
// (docs/models/rollover.md; shared/reference/validation-data.md: dy_c = B^2 tan(phi) / (12 h)).
//
// Section frame: y across the tank, z up, origin at the section's centre (the tank frame's y, z).
// Tilt convention: gravity in the section frame points along (sin theta, -cos theta). theta = 0
// is straight down; theta > 0 leans it towards +y, where the liquid then gathers. A tank rolled
// by phi about +x (its +y side raised) under vertical gravity has theta = -phi; a tank with
// lateral acceleration a_y (towards +y) sees apparent gravity g - a, so theta = -atan(a_y / g).
#pragma once

namespace cargodyn::geometry {

/// A point of a tank cross-section [m, section frame].
struct SectionPoint {
    double y = 0.0;
    double z = 0.0;
};

/// The liquid of a partly filled, tilted cross-section.
struct LiquidSection {
    SectionPoint centroid;      ///< centre of the liquid area, from the section centre [m]
    /// Free surface's signed distance from the section centre, against gravity: the liquid is
    /// {p : p . (-sin theta, cos theta) <= surface_level} [m].
    double surface_level = 0.0;
};

/// Liquid filling the area fraction `fill` in (0, 1) of a rectangle `width` (y) by `height` (z)
/// [m] centred on the origin, gravity at `theta` in (-pi/2, pi/2) [rad]. Exact up to rounding:
/// the level by bisection on the clipped polygon's area, its centroid by the shoelace formula.
/// Throws GeometryError for a size <= 0, a fill outside (0, 1) or theta outside the interval.
LiquidSection rectangle_liquid(double width, double height, double fill, double theta);

/// Liquid filling the area fraction `fill` in (0, 1) of a circle of `radius` [m] centred on the
/// origin, gravity at any `theta` [rad]: a circular segment, its centroid on the diameter along
/// gravity at circular_segment_centroid_distance from the centre, whatever theta.
/// Throws GeometryError for radius <= 0 or a fill outside (0, 1).
LiquidSection circle_liquid(double radius, double fill, double theta);

/// Distance of a circular segment's centroid from the circle's centre [m]:
/// 4 R sin^3(phi/2) / (3 (phi - sin phi)) for radius R [m] and the segment's central angle phi
/// in (0, 2 pi) [rad] (the segment's area is R^2 (phi - sin phi) / 2).
double circular_segment_centroid_distance(double radius, double segment_angle);

/// Central angle phi of the circular segment whose area is `fill` of the circle's,
/// (phi - sin phi) / (2 pi) = fill, for fill in (0, 1) [rad].
double circular_segment_angle(double fill);

}  // namespace cargodyn::geometry
