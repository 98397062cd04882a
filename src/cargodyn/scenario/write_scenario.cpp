// Scenario → TOML text, table by table in load_scenario's order and with its key names. Every
// reader in load_scenario.cpp, output_config.hpp, coupling_config.cpp and vehicle_tables.cpp has
// its writer here; write_scenario_test.cpp fails when the two disagree (a key left out, a key
// the loader does not know, a value that does not read back bit for bit).

#include "cargodyn/scenario/write_scenario.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace cargodyn::scenario {
namespace {

/// A TOML basic string: quotes, backslashes and control characters escaped (TOML 1.0, "String").
std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (u < 0x20 || u == 0x7f) {
            out += fmt::format("\\u{:04X}", u);
        } else {
            out += c;
        }
    }
    return out + "\"";
}

/// fmt's shortest form reads back to the same double; "1" would read as a TOML integer, so a
/// number without a point or an exponent gets ".0".
std::string number_text(double x) {
    std::string text = fmt::format("{}", x);
    if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
    return text;
}

/// The value x whose `forward(x)` gives `wanted` exactly, searched a few units in the last place
/// around `guess`: a key given in other units (degrees, km/h) must read back to the same double.
template <class Forward>
double preimage(double wanted, double guess, Forward forward) {
    double below = guess, above = guess;
    for (int k = 0; k < 16; ++k) {
        if (forward(below) == wanted) return below;
        if (forward(above) == wanted) return above;
        below = std::nextafter(below, -INFINITY);
        above = std::nextafter(above, INFINITY);
    }
    throw Error(fmt::format("write_scenario: no value reads back as {} (guess {})", wanted, guess));
}

/// Accumulates `[table]` headers and `key = value` lines.
class TomlText {
public:
    explicit TomlText(std::filesystem::path relative_to) : relative_to_(std::move(relative_to)) {}
    void table(const std::string& name) { text_ += fmt::format("{}[{}]\n", text_.empty() ? "" : "\n", name); }
    void comment(const std::string& line) { text_ += "# " + line + "\n"; }
    void key(const std::string& k, double x) { line(k, number_text(x)); }
    void key(const std::string& k, long long i) { line(k, fmt::format("{}", i)); }
    void key(const std::string& k, int i) { key(k, static_cast<long long>(i)); }
    void key(const std::string& k, bool b) { line(k, b ? "true" : "false"); }
    void key(const std::string& k, const char* s) { line(k, quoted(s)); }
    void key(const std::string& k, const std::string& s) { line(k, quoted(s)); }
    void key(const std::string& k, const std::filesystem::path& p) {
        const auto absolute = std::filesystem::absolute(p);
        line(k, quoted(relative_to_.empty()
                           ? absolute.string()
                           : absolute.lexically_relative(std::filesystem::absolute(relative_to_)).string()));
    }
    void key(const std::string& k, const std::array<double, 3>& a) {
        line(k, fmt::format("[{}, {}, {}]", number_text(a[0]), number_text(a[1]), number_text(a[2])));
    }
    void key(const std::string& k, const Vec3& v) { key(k, std::array<double, 3>{v.x(), v.y(), v.z()}); }
    const std::string& text() const { return text_; }

private:
    void line(const std::string& k, const std::string& value) { text_ += k + " = " + value + "\n"; }
    std::filesystem::path relative_to_;  // empty: absolute paths
    std::string text_;
};

void write_run(TomlText& t, const RunConfig& run) {
    t.table("run");
    t.key("name", run.name);
    t.key("duration", run.duration);
    t.key("seed", static_cast<long long>(run.seed));
    t.key("threads", run.threads);
}

void write_tank(TomlText& t, const TankConfig& tank) {
    t.table("tank");
    switch (tank.shape) {
        case TankShape::box:
            t.key("shape", "box");
            t.key("length", tank.length);
            t.key("width", tank.width);
            t.key("height", tank.height);
            break;
        case TankShape::cylinder:
            t.key("shape", "cylinder");
            t.key("radius", tank.radius);
            t.key("length", tank.length);
            t.key("segments", tank.segments);
            break;
        case TankShape::stl:
            t.key("shape", "stl");
            t.key("mesh", tank.mesh);
            break;
    }
    if (tank.shape != TankShape::stl) {
        t.key("compartments", tank.compartments);
        t.key("baffle_thickness", tank.baffle_thickness);
    }
    if (tank.reference_point)
        t.key("reference_point", *tank.reference_point);
    else
        t.comment("reference_point: absent, so the builder's centre (an STL mesh: its volume's centroid)");
}

void write_granular(TomlText& t, const GranularConfig& g) {
    t.table("cargo.granular");
    t.key("radius", g.radius);
    t.key("density", g.density);
    t.key("restitution", g.restitution);
    t.key("friction", g.friction);
    t.key("wall_friction", g.wall_friction);
    t.key("rolling_friction", g.rolling_friction);
    // the law and its own parameters, as its leaf declares them
    t.key("law", g.law);
    dem::for_each_law_parameter(g.law, g.law_parameters,
                                [&](const auto& d, double value) { t.key(d.key, value); });
    if (g.time_step)
        t.key("time_step", *g.time_step);
    else
        t.comment("time_step: absent, so derived from the stiffness and the mass (time_step_safety)");
    t.key("time_step_safety", g.time_step_safety);
    t.key("skin", g.skin);
}

void write_liquid(TomlText& t, const LiquidConfig& l) {
    t.table("cargo.liquid");
    t.key("spacing", l.spacing);
    t.key("density", l.density);
    t.key("speed_of_sound", l.speed_of_sound);
    t.key("gamma", l.gamma);
    t.key("kernel", l.kernel);
    t.key("smoothing_ratio", l.smoothing_ratio);
    t.key("artificial_viscosity", l.artificial_viscosity);
    t.key("density_diffusion", l.density_diffusion);
    t.key("kinematic_viscosity", l.kinematic_viscosity);
    t.key("courant", l.courant);
    t.key("integrator", l.integrator);
    // the wall method and its own parameters, as its leaf declares them
    t.key("wall", l.wall);
    sph::for_each_wall_parameter(l.wall, l.wall_parameters,
                                 [&](const auto& d, double value) { t.key(d.key, value); });
}

void write_reduced(TomlText& t, const ReducedConfig& r, bool liquid) {
    t.table("cargo.reduced");
    if (liquid) {
        t.key("modes", r.modes);
        t.key("damping_ratio", r.damping_ratio);
        t.key("roll_inertia_factor", r.roll_inertia_factor);
        t.key("pitch_inertia_factor", r.pitch_inertia_factor);
        t.key("yaw_inertia_factor", r.yaw_inertia_factor);
    } else {
        const cargo::HeapParameters& h = r.heap;
        t.key("friction", h.friction);
        t.key("clearance_along", h.clearance_along);
        t.key("clearance_across", h.clearance_across);
        t.key("stop_frequency_hz", h.stop_frequency_hz);
        t.key("restitution", h.restitution);
        t.key("repose_angle_along_deg", h.repose_angle_along_deg);
        t.key("repose_angle_across_deg", h.repose_angle_across_deg);
        t.key("flowing_fraction", h.flowing_fraction);
    }
    if (r.parameters) t.key("parameters", *r.parameters);
}

void write_cargo(TomlText& t, const CargoConfig& c) {
    t.table("cargo");
    t.key("model", c.model == CargoModelKind::rigid     ? "rigid"
                   : c.model == CargoModelKind::reduced ? "reduced"
                   : c.model == CargoModelKind::liquid  ? "liquid"
                                                        : "granular");
    if (c.fill_fraction) t.key("fill_fraction", *c.fill_fraction);
    if (c.mass) t.key("mass", *c.mass);
    if (c.checkpoint) t.key("checkpoint", *c.checkpoint);
    // the loader reads the jitter and [cargo.granular], or [cargo.liquid], by what settles
    if (c.settles_as == CargoModelKind::liquid) {
        write_liquid(t, c.liquid);
    } else {
        t.key("jitter", c.jitter);
        if (c.solid_fraction) t.key("solid_fraction", *c.solid_fraction);
        write_granular(t, c.granular);
    }
    if (c.model == CargoModelKind::reduced) write_reduced(t, c.reduced, c.settles_as == CargoModelKind::liquid);
}

void write_settling(TomlText& t, const SettlingConfig& s) {
    t.table("settling");
    t.key("damping_boost", s.damping_boost);
    t.key("energy_rate_threshold", s.energy_rate_threshold);
    t.key("max_time", s.max_time);
    t.key("min_time", s.min_time);
    t.key("drift_threshold", s.drift_threshold);
}

void write_motion(TomlText& t, const MotionConfig& m) {
    t.table("motion");
    switch (m.kind) {
        case MotionKind::rest:
            t.key("kind", "rest");
            break;
        case MotionKind::constant_acceleration:
            t.key("kind", "constant_acceleration");
            t.key("acceleration", m.acceleration);
            t.key("ramp_time", m.ramp_time);
            t.key("initial_velocity", m.initial_velocity);
            break;
        case MotionKind::sine:
            t.key("kind", "sine");
            t.key("amplitude", m.amplitude);
            t.key("frequency", m.frequency);
            break;
        case MotionKind::roll_sine: {
            t.key("kind", "roll_sine");
            // read as deg * pi / 180 (load_scenario.cpp, read_motion)
            const auto to_radians = [](double deg) { return deg * std::numbers::pi / 180.0; };
            t.key("roll_amplitude_deg",
                  preimage(m.roll_amplitude, m.roll_amplitude * 180.0 / std::numbers::pi, to_radians));
            t.key("frequency", m.frequency);
            t.key("roll_axis_point", m.roll_axis_point);
            break;
        }
        case MotionKind::table:
            t.key("kind", "table");
            t.key("table", m.table);
            break;
    }
}

void write_output(TomlText& t, const OutputConfig& o, bool vehicle_run) {
    t.table("output");
    t.key("frames_per_second", o.frames_per_second);
    t.key("samples_per_second", samples_per_second(o, vehicle_run));
    t.key("figures", o.figures);
    t.key("csv_precision", o.csv_precision);
}

void write_body(TomlText& t, const vehicle::BodyMass& b) {
    t.key("mass", b.mass);
    t.key("centre", b.centre);
    t.key("inertia", b.inertia);
    t.key("products", b.products);
}

void write_vehicle(TomlText& t, const VehicleScenario& v) {
    t.table("vehicle");
    t.key("file", v.vehicle_file);
    if (v.mjcf) t.key("mjcf", *v.mjcf);
    t.key("timestep", v.truck.timestep);
    if (v.truck.rigid) t.key("rigid", true);  // made rigid once, whoever asked for it
    // the equivalent rigid cargo as the run has it (the vehicle file's, or the scenario's own)
    t.table("vehicle.cargo");
    write_body(t, v.truck.tank.cargo);
}

void write_manoeuvre(TomlText& t, const vehicle::ManoeuvreConfig& m) {
    t.table("manoeuvre");
    switch (m.kind) {
        case vehicle::ManoeuvreKind::braking: t.key("kind", "braking"); break;
        case vehicle::ManoeuvreKind::double_lane_change: t.key("kind", "double_lane_change"); break;
        case vehicle::ManoeuvreKind::straight: t.key("kind", "straight"); break;
        case vehicle::ManoeuvreKind::tilt_table: t.key("kind", "tilt_table"); break;
        case vehicle::ManoeuvreKind::steady_state_circle: t.key("kind", "steady_state_circle"); break;
    }
    // entry_speed allows up to 40 m/s, entry_speed_kmh up to 150 km/h (41.7 m/s); the tilt
    // table's truck stands
    if (m.kind == vehicle::ManoeuvreKind::tilt_table)
        ;
    else if (m.entry_speed <= 40.0)
        t.key("entry_speed", m.entry_speed);
    else
        t.key("entry_speed_kmh", preimage(m.entry_speed, m.entry_speed * 3.6, [](double kmh) { return kmh / 3.6; }));
    t.key("time_limit", m.time_limit);
    t.key("road_friction", m.road_friction);
    t.key("settle_time", m.settle_time);
    if (m.kind == vehicle::ManoeuvreKind::braking) {
        t.key("brake_torque_front", m.brake_torque[0]);  // a load case, as its torques
        t.key("brake_torque_rear", m.brake_torque[1]);
        t.key("brake_start_time", m.brake_start_time);
        t.key("standstill_speed", m.standstill_speed);
    }
    if (m.kind == vehicle::ManoeuvreKind::double_lane_change) {
        t.key("run_up", m.run_up);
        t.key("lane_offset", m.lane_offset);
    }
    if (m.kind == vehicle::ManoeuvreKind::steady_state_circle) {
        t.key("circle_radius", m.circle_radius);
        t.key("circle_hold", m.circle_hold);
        t.key("lateral_acceleration_rate", m.lateral_acceleration_rate);
        t.key("max_path_deviation", m.max_path_deviation);
        t.key("gradient_min", m.gradient_range[0]);
        t.key("gradient_max", m.gradient_range[1]);
        t.key("lift_threshold", m.lift_threshold);
        t.key("lift_time", m.lift_time);
    }
    if (m.kind == vehicle::ManoeuvreKind::tilt_table) {
        // as read_tilt_table reads them
        const auto to_radians = [](double deg) { return deg * (std::numbers::pi / 180.0); };
        const auto in_degrees = [&](double rad) { return preimage(rad, rad * 180.0 / std::numbers::pi, to_radians); };
        t.key("tilt_start_time", m.tilt_start_time);
        t.key("tilt_rate_deg_s", in_degrees(m.tilt_rate));
        t.key("max_tilt_angle_deg", in_degrees(m.max_tilt_angle));
        t.key("lift_threshold", m.lift_threshold);
        t.key("lift_time", m.lift_time);
        t.key("lift_hold", m.lift_hold);
        t.key("parking_brake_torque", m.parking_brake_torque);
        t.key("srt_threshold", m.srt_threshold);
    }
}

void write_driver(TomlText& t, const vehicle::DriverParameters& d) {
    t.table("driver");
    t.key("preview_distance", d.preview_distance);
    t.key("proportional_gain", d.proportional_gain);
    t.key("integral_gain", d.integral_gain);
    t.key("derivative_gain", d.derivative_gain);
    t.key("actuator_time_constant", d.actuator_time_constant);
    t.key("speed_hold", d.speed_hold);
    t.key("speed_gain", d.speed_gain);
    t.key("speed_integral_gain", d.speed_integral_gain);
    t.key("max_drive_torque", d.max_drive_torque);
}

void write_coupling(TomlText& t, const CouplingConfig& c) {
    t.table("coupling");
    t.key("exchange_interval", c.exchange_interval);
    t.key("transport", transport_keyword(c.transport));
    t.key("host", c.host);
    t.key("port", c.port);
    // by the transport, not by whether a token was given, so that resolving stays idempotent
    if (c.transport == Transport::tcp) t.comment("token: never written here (a secret); add it to rerun over TCP");
    t.key("timeout", c.timeout);
    if (c.transport == Transport::fmu) t.key("fmu", c.fmu);
    t.key("rigid_split", c.rigid_split);
}

}  // namespace

std::string write_scenario(const Scenario& s, const std::filesystem::path& paths_relative_to) {
    TomlText t(paths_relative_to);
    // no source path here: the resolved file of a resolved file is then the same text (the
    // summary's provenance names the scenario file and its hash)
    t.comment("The scenario as it was read: every key, defaults filled in (cargodyn write_scenario).");
    t.comment("`cargodyn run` on this file gives the same run.");
    write_run(t, s.run);
    if (s.has_cargo) {
        write_tank(t, s.tank);
        write_cargo(t, s.cargo);
        write_settling(t, s.settling);
    }
    if (s.motion) write_motion(t, *s.motion);
    write_output(t, s.output, s.has_vehicle);
    if (s.vehicle) {
        write_vehicle(t, *s.vehicle);
        write_manoeuvre(t, s.vehicle->manoeuvre);
        write_driver(t, s.vehicle->driver);
    }
    if (s.coupling) write_coupling(t, *s.coupling);
    return t.text();
}

}  // namespace cargodyn::scenario
