#include "cargodyn/cargo/reduced_granular_model.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/tilted_fill.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cargodyn::cargo {

namespace {

/// A circular compartment's segment: its area fraction and mean depth (area over surface width).
struct Segment {
    double fill, mean_depth;
};

Segment circle_segment(const HeapCompartment& c) {
    const double r = 0.5 * c.width;
    const double phi = 2.0 * std::acos(std::clamp(1.0 - c.depth / r, -1.0, 1.0));
    const double area = 0.5 * r * r * (phi - std::sin(phi));
    return {area / (std::numbers::pi * r * r), area / (2.0 * r * std::sin(0.5 * phi))};
}

/// The wedge's centroid shift of a bed of depth h and length l along the tilt: along, up.
std::pair<double, double> wedge_shift(double length, double depth, double slope) {
    const double t = std::tan(slope);
    return {t * length * length / (12.0 * depth), t * t * length * length / (24.0 * depth)};
}

/// Damping ratio of a linear spring-dashpot whose half cycle restitutes `e` of the speed.
double damping_for(double e) {
    const double l = std::log(std::max(e, 1e-6));
    return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

/// The stop's acceleration on a bed at `s` moving at `u` along one axis, clearance `d`: a
/// spring-dashpot beyond the clearance that pushes only (never pulls the bed back in).
double stop_acceleration(double s, double u, double d, double omega, double zeta) {
    const double beyond = s > d ? s - d : s < -d ? s + d : 0.0;
    if (beyond == 0.0) return 0.0;
    const double a = -omega * (omega * beyond + 2.0 * zeta * u);
    return a * beyond < 0.0 ? a : 0.0;
}

/// The surface slope moved towards the repose limit of apparent tilt `tilt`, at most `rate` h.
double relax_slope(double slope, double tilt, double repose, double rate, double h, double limit) {
    double target = slope;
    if (slope < tilt - repose) target = tilt - repose;
    if (slope > tilt + repose) target = tilt + repose;
    target = std::clamp(target, -limit, limit);
    return slope + std::clamp(target - slope, -rate * h, rate * h);
}

}  // namespace

Vec3 heap_shift(const HeapCompartment& c, double along, double across) {
    Vec3 shift = Vec3::Zero();
    if (c.section == HeapSection::box) {
        const auto [x, zx] = wedge_shift(c.length, c.depth, along);
        const auto [y, zy] = wedge_shift(c.width, c.depth, across);
        return Vec3(x, y, zx + zy);
    }
    const Segment seg = circle_segment(c);
    const auto [x, zx] = wedge_shift(c.length, seg.mean_depth, along);
    const double r = 0.5 * c.width;
    const auto level = geometry::circle_liquid(r, seg.fill, 0.0).centroid;
    const auto tilted = geometry::circle_liquid(r, seg.fill, across).centroid;
    shift = Vec3(x, tilted.y - level.y, zx + tilted.z - level.z);
    return shift;
}

double max_heap_slope(const HeapCompartment& c, bool along) {
    if (c.section == HeapSection::circle) {
        if (!along) return 1.2;  // the segment's centroid formula holds at any tilt
        const double h = circle_segment(c).mean_depth;
        return std::atan(2.0 * std::min(h, c.height - c.depth) / c.length);
    }
    const double span = along ? c.length : c.width;
    return std::atan(2.0 * std::min(c.depth, c.height - c.depth) / span);
}

ReducedGranularModel::ReducedGranularModel(const CargoProperties& twin,
                                           std::vector<HeapCompartment> compartments,
                                           const HeapParameters& p, geometry::TriangleMesh tank,
                                           Vec3 gravity_world)
    : ReducedCargoModel(twin, std::move(tank), std::min(1e-3, 1.0 / p.stop_frequency_hz / 20.0),
                        gravity_world),
      compartments_(std::move(compartments)), parameters_(p), beds_(compartments_.size()),
      stop_omega_(2.0 * std::numbers::pi * p.stop_frequency_hz),
      repose_(p.repose_angle_deg * std::numbers::pi / 180.0),
      shift_rate_(p.shift_rate_deg_s * std::numbers::pi / 180.0) {
    if (!(p.friction >= 0.0) || !(p.clearance_along >= 0.0) || !(p.clearance_across >= 0.0) ||
        !(p.stop_frequency_hz > 0.0) || !(p.restitution >= 0.0 && p.restitution <= 1.0) ||
        !(p.repose_angle_deg >= 0.0 && p.repose_angle_deg < 90.0) || !(p.shift_rate_deg_s >= 0.0))
        throw SimulationError("reduced granular: a parameter is out of range (friction, clearances, "
                              "shift rate >= 0, stop frequency > 0, restitution in [0, 1], repose "
                              "angle in [0, 90) deg)");
    for (const HeapCompartment& c : compartments_)
        if (!(c.depth > 0.0) || !(c.depth < c.height) || !(c.length > 0.0) || !(c.width > 0.0))
            throw SimulationError(fmt::format(
                "reduced granular: a compartment's bed is {} m deep in a section {} m high and "
                "{} m long; expected 0 < depth < height",
                c.depth, c.height, c.length));
}

Vec3 ReducedGranularModel::displacement(std::size_t k) const {
    const Bed& b = beds_[k];
    return Vec3(b.sx, b.sy, 0.0) + heap_shift(compartments_[k], b.along, b.across);
}

void ReducedGranularModel::step(double h, const FrameLoads& /*begin*/, const FrameLoads& end) {
    // the end's loads throughout: the friction and the stop are implicit in the velocity
    const HeapParameters& p = parameters_;
    const double zeta = damping_for(p.restitution);
    const Vec3& w = end.angular_velocity_tank;
    for (std::size_t k = 0; k < beds_.size(); ++k) {
        Bed& b = beds_[k];
        const HeapCompartment& c = compartments_[k];
        const Vec3 f = specific_force(end, c.centre + displacement(k));
        const Vec3 coriolis = -2.0 * w.cross(Vec3(b.ux, b.uy, 0.0));
        // the slide: the bed's trial velocity, then Coulomb's friction impulse, at most to rest
        const double drive_x = f.x() + coriolis.x() +
                               stop_acceleration(b.sx, b.ux, p.clearance_along, stop_omega_, zeta);
        const double drive_y = f.y() + coriolis.y() +
                               stop_acceleration(b.sy, b.uy, p.clearance_across, stop_omega_, zeta);
        double ux = b.ux + h * drive_x, uy = b.uy + h * drive_y;
        const double speed = std::hypot(ux, uy);
        const double limit = h * p.friction * std::max(0.0, -f.z());
        if (speed <= limit) {
            ux = uy = 0.0;
        } else {
            ux -= limit * ux / speed, uy -= limit * uy / speed;
        }
        b.ax = (ux - b.ux) / h, b.ay = (uy - b.uy) / h;
        b.ux = ux, b.uy = uy;
        b.sx += h * ux, b.sy += h * uy;
        // the heap: the surface follows the apparent gravity where it leans past the repose
        const double up = std::max(1e-9, -f.z());
        b.along = relax_slope(b.along, std::atan2(f.x(), up), repose_, shift_rate_, h,
                              max_heap_slope(c, true));
        b.across = relax_slope(b.across, std::atan2(f.y(), up), repose_, shift_rate_, h,
                               max_heap_slope(c, false));
    }
}

Wrench ReducedGranularModel::extra_wrench(const FrameLoads& loads) const {
    Wrench extra;
    const Vec3& w = loads.angular_velocity_tank;
    for (std::size_t k = 0; k < beds_.size(); ++k) {
        const Bed& b = beds_[k];
        const HeapCompartment& c = compartments_[k];
        const Vec3 at = c.centre + displacement(k);
        // the bed's force on the tank, m (f(r) - a_rel - 2 Omega x v_rel), less the twin's;
        // the heap's own shift is slow and its acceleration left out
        const Vec3 force = c.mass * (specific_force(loads, at) - Vec3(b.ax, b.ay, 0.0) -
                                     2.0 * w.cross(Vec3(b.ux, b.uy, 0.0)));
        const Vec3 twin = c.mass * specific_force(loads, c.centre);
        extra.force += force - twin;
        extra.torque += at.cross(force) - c.centre.cross(twin);
    }
    return extra;
}

Vec3 ReducedGranularModel::moment_of_displacement() const {
    Vec3 m = Vec3::Zero();
    for (std::size_t k = 0; k < beds_.size(); ++k) m += compartments_[k].mass * displacement(k);
    return m;
}

double ReducedGranularModel::kinetic_energy() const {
    double e = 0.0;
    for (std::size_t k = 0; k < beds_.size(); ++k)
        e += 0.5 * compartments_[k].mass * (beds_[k].ux * beds_[k].ux + beds_[k].uy * beds_[k].uy);
    return e;
}

std::pair<double, double> ReducedGranularModel::slopes(std::size_t k) const {
    return {beds_[k].along, beds_[k].across};
}

std::pair<double, double> ReducedGranularModel::slide(std::size_t k) const {
    return {beds_[k].sx, beds_[k].sy};
}

std::vector<CargoColumn> ReducedGranularModel::columns() const {
    std::vector<CargoColumn> c;
    for (std::size_t k = 0; k < beds_.size(); ++k) {
        for (const char* axis : {"x", "y"})
            c.push_back({fmt::format("bed_shift_{}_{}", k + 1, axis), "m",
                         fmt::format("peak_bed_shift_{}_{}_m", k + 1, axis)});
        for (const char* axis : {"along", "across"})
            c.push_back({fmt::format("surface_slope_{}_{}", k + 1, axis), "deg", ""});
    }
    return c;
}

void ReducedGranularModel::sample(std::vector<double>& row) const {
    for (std::size_t k = 0; k < beds_.size(); ++k) {
        const Vec3 d = displacement(k);
        row.push_back(d.x());
        row.push_back(d.y());
        row.push_back(beds_[k].along * 180.0 / std::numbers::pi);
        row.push_back(beds_[k].across * 180.0 / std::numbers::pi);
    }
}

std::vector<double> ReducedGranularModel::element_state() const {
    std::vector<double> s;
    for (const Bed& b : beds_) s.insert(s.end(), {b.sx, b.sy, b.ux, b.uy, b.ax, b.ay, b.along, b.across});
    return s;
}

void ReducedGranularModel::set_element_state(std::span<const double> s) {
    for (std::size_t k = 0; k < beds_.size(); ++k) {
        const double* v = s.data() + 8 * k;
        beds_[k] = {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
    }
}

std::unique_ptr<CargoModel> ReducedGranularModel::clone() const {
    return std::make_unique<ReducedGranularModel>(*this);
}

std::string ReducedGranularModel::label() const {
    return fmt::format("reduced granular bed of {:.0f} kg in {} compartment(s)", properties().mass,
                       compartments_.size());
}

void ReducedGranularModel::add_model_summary(io::JsonValue& reduced) const {
    const HeapParameters& p = parameters_;
    const double deg = 180.0 / std::numbers::pi;
    reduced["friction"] = p.friction;
    reduced["clearance_along_m"] = p.clearance_along;
    reduced["clearance_across_m"] = p.clearance_across;
    reduced["stop_frequency_hz"] = p.stop_frequency_hz;
    reduced["restitution"] = p.restitution;
    reduced["repose_angle_deg"] = p.repose_angle_deg;
    reduced["shift_rate_deg_s"] = p.shift_rate_deg_s;
    io::JsonValue final_slopes = io::JsonValue::array();
    for (const Bed& b : beds_) final_slopes.push_back(io::JsonValue::array({b.along * deg, b.across * deg}));
    reduced["final_surface_slopes_deg"] = std::move(final_slopes);
}

}  // namespace cargodyn::cargo
