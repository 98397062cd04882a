#include "cargodyn/cargo/reduced_liquid_model.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/core.h>

#include <cmath>
#include <numbers>

namespace cargodyn::cargo {

namespace {

void check_modes(const SloshCompartment& c, std::size_t index) {
    double along = 0.0, across = 0.0;
    for (const auto* modes : {&c.along, &c.across})
        for (const SloshMode& m : *modes) {
            if (!(m.frequency > 0.0) || !(m.mass >= 0.0) || !(m.damping_ratio >= 0.0) || !std::isfinite(m.height))
                throw SimulationError(fmt::format(
                    "reduced liquid: compartment {} has a mode with frequency {} rad/s, mass {} kg, "
                    "height {} m, damping ratio {}; expected frequency > 0, mass >= 0, damping >= 0",
                    index + 1, m.frequency, m.mass, m.height, m.damping_ratio));
            (modes == &c.along ? along : across) += m.mass;
        }
    if (along > c.mass * (1.0 + 1e-9) || across > c.mass * (1.0 + 1e-9))
        throw SimulationError(fmt::format(
            "reduced liquid: compartment {} holds {:.1f} kg, but its modes move {:.1f} kg along and "
            "{:.1f} kg across",
            index + 1, c.mass, along, across));
}

}  // namespace

double liquid_max_step(const std::vector<SloshCompartment>& compartments) {
    double step = 1e-3;
    for (const auto& c : compartments)
        for (const auto* modes : {&c.along, &c.across})
            for (const SloshMode& m : *modes)
                step = std::min(step, 2.0 * std::numbers::pi / m.frequency / 50.0);
    return step;
}

ReducedLiquidModel::ReducedLiquidModel(const CargoProperties& twin,
                                       std::vector<SloshCompartment> compartments,
                                       geometry::TriangleMesh tank, Vec3 gravity_world,
                                       Vec3 inertia_change)
    : ReducedCargoModel(twin, std::move(tank), liquid_max_step(compartments), gravity_world),
      compartments_(std::move(compartments)), inertia_change_(inertia_change) {
    for (std::size_t k = 0; k < compartments_.size(); ++k) {
        const SloshCompartment& c = compartments_[k];
        check_modes(c, k);
        for (const auto* modes : {&c.along, &c.across})
            for (const SloshMode& m : *modes)
                elements_.push_back({c.centre + Vec3(0.0, 0.0, m.height),
                                     modes == &c.along ? Vec3::UnitX() : Vec3::UnitY(), m.mass,
                                     m.frequency, m.damping_ratio});
    }
}

double ReducedLiquidModel::acceleration(const Element& e, double q, double v, const FrameLoads& loads) {
    // along its axis the mass feels the specific force where it is; the Coriolis force is normal
    // to the axis, the constraint takes it
    const Vec3 at = e.rest + q * e.axis;
    return e.axis.dot(specific_force(loads, at)) - e.omega * (e.omega * q + 2.0 * e.zeta * v);
}

void ReducedLiquidModel::step(double h, const FrameLoads& begin, const FrameLoads& end) {
    // classical Runge-Kutta per mode (the modes are independent given the tank's motion)
    const FrameLoads mid = lerp(begin, end, 0.5);
    for (Element& e : elements_) {
        const double q = e.q, v = e.v;
        const double a1 = acceleration(e, q, v, begin);
        const double q2 = q + 0.5 * h * v, v2 = v + 0.5 * h * a1;
        const double a2 = acceleration(e, q2, v2, mid);
        const double q3 = q + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
        const double a3 = acceleration(e, q3, v3, mid);
        const double q4 = q + h * v3, v4 = v + h * a3;
        const double a4 = acceleration(e, q4, v4, end);
        e.q = q + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
        e.v = v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    }
}

Wrench ReducedLiquidModel::extra_wrench(const FrameLoads& loads) const {
    Wrench extra;
    // the inertia the frozen twin has beyond the liquid's: a couple, the same about any point
    extra.torque = -inertia_change_.cwiseProduct(loads.angular_acceleration_tank);
    const Vec3& w = loads.angular_velocity_tank;
    for (const Element& e : elements_) {
        const Vec3 at = e.rest + e.q * e.axis;
        const double a_rel = acceleration(e, e.q, e.v, loads);
        // the mass's force on the tank, m (f(r) - a_rel - 2 Omega x v_rel), less the twin's share
        const Vec3 force = e.mass * (specific_force(loads, at) - a_rel * e.axis - 2.0 * e.v * w.cross(e.axis));
        const Vec3 twin = e.mass * specific_force(loads, e.rest);
        extra.force += force - twin;
        extra.torque += at.cross(force) - e.rest.cross(twin);
    }
    return extra;
}

Vec3 ReducedLiquidModel::moment_of_displacement() const {
    Vec3 moment = Vec3::Zero();
    for (const Element& e : elements_) moment += e.mass * e.q * e.axis;
    return moment;
}

double ReducedLiquidModel::kinetic_energy() const {
    double energy = 0.0;
    for (const Element& e : elements_) energy += 0.5 * e.mass * e.v * e.v;
    return energy;
}

double ReducedLiquidModel::mode_energy(const Vec3& f) const {
    double energy = 0.0;
    for (const Element& e : elements_)
        energy += e.mass * (0.5 * e.v * e.v + 0.5 * e.omega * e.omega * e.q * e.q - e.q * e.axis.dot(f));
    return energy;
}

std::vector<double> ReducedLiquidModel::displacements() const {
    std::vector<double> q;
    for (const Element& e : elements_) q.push_back(e.q);
    return q;
}

std::vector<CargoColumn> ReducedLiquidModel::columns() const {
    std::vector<CargoColumn> c;
    for (std::size_t k = 0; k < compartments_.size(); ++k)
        for (const char* axis : {"x", "y"})
            c.push_back({fmt::format("slosh_shift_{}_{}", k + 1, axis), "m",
                         fmt::format("peak_slosh_shift_{}_{}_m", k + 1, axis)});
    return c;
}

void ReducedLiquidModel::sample(std::vector<double>& row) const {
    // each compartment's centre of gravity moved by its modes, along x and y
    std::size_t element = 0;
    for (const SloshCompartment& c : compartments_) {
        Vec3 moment = Vec3::Zero();
        for (std::size_t n = 0; n < c.along.size() + c.across.size(); ++n, ++element)
            moment += elements_[element].mass * elements_[element].q * elements_[element].axis;
        row.push_back(std::abs(moment.x() / c.mass));
        row.push_back(std::abs(moment.y() / c.mass));
    }
}

std::vector<double> ReducedLiquidModel::element_state() const {
    std::vector<double> s;
    for (const Element& e : elements_) s.insert(s.end(), {e.q, e.v});
    return s;
}

void ReducedLiquidModel::set_element_state(std::span<const double> s) {
    for (std::size_t k = 0; k < elements_.size(); ++k) elements_[k].q = s[2 * k], elements_[k].v = s[2 * k + 1];
}

std::unique_ptr<CargoModel> ReducedLiquidModel::clone() const {
    return std::make_unique<ReducedLiquidModel>(*this);
}

std::string ReducedLiquidModel::label() const {
    return fmt::format("reduced liquid of {:.0f} kg, {} modes", properties().mass, elements_.size());
}

void ReducedLiquidModel::add_model_summary(io::JsonValue& reduced) const {
    io::JsonValue list = io::JsonValue::array();
    for (const SloshCompartment& c : compartments_) {
        io::JsonValue o = io::JsonValue::object();
        o["mass_kg"] = c.mass;
        o["source"] = c.source;
        for (const auto* modes : {&c.along, &c.across}) {
            io::JsonValue ms = io::JsonValue::array();
            for (const SloshMode& m : *modes) {
                io::JsonValue j = io::JsonValue::object();
                j["frequency_hz"] = m.frequency / (2.0 * std::numbers::pi);
                j["mass_kg"] = m.mass;
                j["height_m"] = m.height;
                j["damping_ratio"] = m.damping_ratio;
                ms.push_back(std::move(j));
            }
            o[modes == &c.along ? "along" : "across"] = std::move(ms);
        }
        list.push_back(std::move(o));
    }
    reduced["compartments"] = std::move(list);
    reduced["inertia_change_kg_m2"] = io::JsonValue::array({inertia_change_.x(), inertia_change_.y(), inertia_change_.z()});
}

}  // namespace cargodyn::cargo
