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

/// Linear interpolation of `y` at `x` in the increasing table `xs` (clamped at its ends).
double interpolate_in(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
    if (x <= xs.front()) return ys.front();
    if (x >= xs.back()) return ys.back();
    const std::size_t k = std::upper_bound(xs.begin(), xs.end(), x) - xs.begin();
    const double w = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
    return (1.0 - w) * ys[k - 1] + w * ys[k];
}

/// Coulomb's friction over a sub-step, implicitly: the trial velocity `v + h drive`, brought to
/// rest if the friction impulse `h limit` can hold it, else reduced by that impulse.
double coulomb(double v, double drive, double limit, double h) {
    const double trial = v + h * drive;
    if (std::abs(trial) <= h * limit) return 0.0;
    return trial - std::copysign(h * limit, trial);
}

}  // namespace

Vec3 heap_shift(const HeapCompartment& c, double along, double across) {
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
    return Vec3(x, tilted.y - level.y, zx + tilted.z - level.z);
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

double ReducedGranularModel::ShiftTable::slope_of(double s) const { return interpolate_in(shift, slope, s); }
double ReducedGranularModel::ShiftTable::rise_of(double s) const { return interpolate_in(shift, rise, s); }

ReducedGranularModel::ReducedGranularModel(const CargoProperties& twin, std::vector<HeapCompartment> compartments,
                                           const HeapParameters& p, geometry::TriangleMesh tank,
                                           Vec3 gravity_world)
    : ReducedCargoModel(twin, std::move(tank), std::min(1e-3, 1.0 / p.stop_frequency_hz / 20.0),
                        gravity_world),
      compartments_(std::move(compartments)), parameters_(p), beds_(compartments_.size()),
      stop_omega_(2.0 * std::numbers::pi * p.stop_frequency_hz), stop_zeta_(damping_for(p.restitution)),
      repose_along_(p.repose_angle_along_deg * std::numbers::pi / 180.0),
      repose_across_(p.repose_angle_across_deg * std::numbers::pi / 180.0) {
    if (!(p.friction >= 0.0) || !(p.clearance_along >= 0.0) || !(p.clearance_across >= 0.0) ||
        !(p.stop_frequency_hz > 0.0) || !(p.restitution >= 0.0 && p.restitution <= 1.0) ||
        !(p.repose_angle_along_deg >= 0.0 && p.repose_angle_along_deg < 90.0) ||
        !(p.repose_angle_across_deg >= 0.0 && p.repose_angle_across_deg < 90.0) || !(p.flowing_fraction >= 0.0 && p.flowing_fraction <= 1.0))
        throw SimulationError("reduced granular: a parameter is out of range (friction, clearances >= 0, "
                              "stop frequency > 0, restitution and flowing fraction in [0, 1], repose "
                              "angles in [0, 90) deg)");
    for (const HeapCompartment& c : compartments_) {
        if (!(c.depth > 0.0) || !(c.depth < c.height) || !(c.length > 0.0) || !(c.width > 0.0))
            throw SimulationError(fmt::format(
                "reduced granular: a compartment's bed is {} m deep in a section {} m high and "
                "{} m long; expected 0 < depth < height",
                c.depth, c.height, c.length));
        std::pair<ShiftTable, ShiftTable> t;
        for (bool along : {true, false}) {
            ShiftTable& table = along ? t.first : t.second;
            const double limit = max_heap_slope(c, along);
            constexpr int n = 400;
            for (int k = 0; k <= n; ++k) {
                const double b = limit * (2.0 * k / n - 1.0);
                const Vec3 d = along ? heap_shift(c, b, 0.0) : heap_shift(c, 0.0, b);
                table.slope.push_back(b);
                table.shift.push_back(along ? d.x() : d.y());
                table.rise.push_back(d.z());
            }
        }
        tables_.push_back(std::move(t));
    }
}

Vec3 ReducedGranularModel::displacement(std::size_t k) const {
    const Bed& b = beds_[k];
    const auto& [along, across] = tables_[k];
    return Vec3(b.x.slide + b.x.heap, b.y.slide + b.y.heap, along.rise_of(b.x.heap) + across.rise_of(b.y.heap));
}

void ReducedGranularModel::step_axis(Axis& a, const ShiftTable& table, double drive, double normal,
                                     double clearance, double repose, double h) const {
    const double slide0 = a.slide_velocity, heap0 = a.heap_velocity;
    // the slide: the whole bed on the floor, its stop beyond the clearance
    const double stop = stop_acceleration(a.slide, a.slide_velocity, clearance, stop_omega_, stop_zeta_);
    a.slide_velocity = coulomb(a.slide_velocity, drive + stop, parameters_.friction * normal, h);
    a.slide += h * a.slide_velocity;
    // the heap: the surface layer on the incline its tilt makes with the apparent horizontal
    const double excess = std::atan2(drive, normal) - table.slope_of(a.heap);
    const double gravity = std::hypot(drive, normal) * parameters_.flowing_fraction;
    a.heap_velocity = coulomb(a.heap_velocity, gravity * std::sin(excess),
                              gravity * std::tan(repose) * std::max(0.0, std::cos(excess)), h);
    a.heap += h * a.heap_velocity;
    if (std::abs(a.heap) >= table.max_shift()) {  // the surface reaches the floor or the roof
        a.heap = std::copysign(table.max_shift(), a.heap);
        a.heap_velocity = 0.0;
    }
    a.slide_acceleration = (a.slide_velocity - slide0) / h;
    a.heap_acceleration = (a.heap_velocity - heap0) / h;
}

void ReducedGranularModel::step(double h, const FrameLoads& /*begin*/, const FrameLoads& end) {
    // the end's loads throughout: the friction and the stop are implicit in the velocity
    const Vec3& w = end.angular_velocity_tank;
    for (std::size_t k = 0; k < beds_.size(); ++k) {
        Bed& b = beds_[k];
        const Vec3 f = specific_force(end, compartments_[k].centre + displacement(k));
        const Vec3 v(b.x.slide_velocity + b.x.heap_velocity, b.y.slide_velocity + b.y.heap_velocity, 0.0);
        const Vec3 drive = f - 2.0 * w.cross(v);
        const double normal = std::max(1e-9, -drive.z());
        step_axis(b.x, tables_[k].first, drive.x(), normal, parameters_.clearance_along, repose_along_, h);
        step_axis(b.y, tables_[k].second, drive.y(), normal, parameters_.clearance_across, repose_across_, h);
    }
}

Wrench ReducedGranularModel::extra_wrench(const FrameLoads& loads) const {
    Wrench extra;
    const Vec3& w = loads.angular_velocity_tank;
    for (std::size_t k = 0; k < beds_.size(); ++k) {
        const Bed& b = beds_[k];
        const HeapCompartment& c = compartments_[k];
        const Vec3 at = c.centre + displacement(k);
        const Vec3 v(b.x.slide_velocity + b.x.heap_velocity, b.y.slide_velocity + b.y.heap_velocity, 0.0);
        // the bed's force on the tank, m (f(r) - a_rel - 2 Omega x v_rel), less the twin's; the
        // heap's flow is in its surface layer, and its inertia acts there
        const Vec3 weight = c.mass * (specific_force(loads, at) - 2.0 * w.cross(v));
        const Vec3 slide = -c.mass * Vec3(b.x.slide_acceleration, b.y.slide_acceleration, 0.0);
        const Vec3 flow = -c.mass * Vec3(b.x.heap_acceleration, b.y.heap_acceleration, 0.0);
        const Vec3 surface = at + Vec3(0.0, 0.0, c.surface_height);
        const Vec3 twin = c.mass * specific_force(loads, c.centre);
        extra.force += weight + slide + flow - twin;
        extra.torque += at.cross(weight + slide) + surface.cross(flow) - c.centre.cross(twin);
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
    for (std::size_t k = 0; k < beds_.size(); ++k) {
        const double vx = beds_[k].x.slide_velocity + beds_[k].x.heap_velocity;
        const double vy = beds_[k].y.slide_velocity + beds_[k].y.heap_velocity;
        e += 0.5 * compartments_[k].mass * (vx * vx + vy * vy);
    }
    return e;
}

std::pair<double, double> ReducedGranularModel::slopes(std::size_t k) const {
    return {tables_[k].first.slope_of(beds_[k].x.heap), tables_[k].second.slope_of(beds_[k].y.heap)};
}

std::pair<double, double> ReducedGranularModel::slide(std::size_t k) const {
    return {beds_[k].x.slide, beds_[k].y.slide};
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
        const auto [along, across] = slopes(k);
        row.insert(row.end(), {d.x(), d.y(), along * 180.0 / std::numbers::pi, across * 180.0 / std::numbers::pi});
    }
}

std::vector<double> ReducedGranularModel::element_state() const {
    std::vector<double> s;
    for (const Bed& b : beds_)
        for (const Axis* a : {&b.x, &b.y})
            s.insert(s.end(), {a->slide, a->slide_velocity, a->heap, a->heap_velocity, a->slide_acceleration,
                               a->heap_acceleration});
    return s;
}

void ReducedGranularModel::set_element_state(std::span<const double> s) {
    std::size_t i = 0;
    for (Bed& b : beds_)
        for (Axis* a : {&b.x, &b.y}) {
            *a = {s[i], s[i + 1], s[i + 2], s[i + 3], s[i + 4], s[i + 5]};
            i += 6;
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
    reduced["friction"] = p.friction;
    reduced["clearance_along_m"] = p.clearance_along;
    reduced["clearance_across_m"] = p.clearance_across;
    reduced["stop_frequency_hz"] = p.stop_frequency_hz;
    reduced["restitution"] = p.restitution;
    reduced["repose_angle_along_deg"] = p.repose_angle_along_deg;
    reduced["repose_angle_across_deg"] = p.repose_angle_across_deg;
    reduced["flowing_fraction"] = p.flowing_fraction;
    io::JsonValue final_slopes = io::JsonValue::array();
    for (std::size_t k = 0; k < beds_.size(); ++k) {
        const auto [along, across] = slopes(k);
        final_slopes.push_back(io::JsonValue::array({along * 180.0 / std::numbers::pi, across * 180.0 / std::numbers::pi}));
    }
    reduced["final_surface_slopes_deg"] = std::move(final_slopes);
}

}  // namespace cargodyn::cargo
