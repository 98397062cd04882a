// Vehicle TOML file and the [vehicle], [manoeuvre], [driver] tables of a scenario.

#include "cargodyn/scenario/vehicle_tables.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "cargodyn/core/error.hpp"
#include "cargodyn/scenario/table_reader.hpp"

namespace cargodyn::scenario {

namespace {

using vehicle::AxleParameters;
using vehicle::BodyMass;
using vehicle::TruckParameters;

Vec3 to_vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }
std::array<double, 3> to_array(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

/// A required sub-table.
TableReader require(TableReader& parent, const std::string& key) {
    auto t = parent.table(key);
    if (!t)
        parent.fail(key, "a table [" + (parent.name().empty() ? key : parent.name() + "." + key) + "]",
                    "nothing");
    return std::move(*t);
}

void read_body(TableReader& r, BodyMass& b) {
    b.mass = r.number("mass", Range::non_negative("kg"));
    b.centre = to_vec(r.vector3("centre", to_array(b.centre), Range::any("m")));
    b.inertia = to_vec(r.vector3("inertia", to_array(b.inertia), Range::non_negative("kg m^2")));
    b.products = to_vec(r.vector3("products", to_array(b.products), Range::any("kg m^2")));
    r.finish();
}

void read_axle(TableReader& r, AxleParameters& a) {
    a.position_x = r.number("position_x", Range::any("m"));
    a.mass = r.number("mass", Range::positive("kg"));
    a.inertia = to_vec(r.vector3("inertia", to_array(a.inertia), Range::positive("kg m^2")));
    a.spring_stiffness = r.number("spring_stiffness", Range::positive("N/m"));
    a.spring_damping = r.number("spring_damping", Range::non_negative("N s/m"));
    a.spring_spacing = r.number("spring_spacing", Range::positive("m"));
    a.anti_roll_stiffness = r.number("anti_roll_stiffness", a.anti_roll_stiffness, Range::non_negative("N m/rad"));
    a.roll_centre_height = r.number("roll_centre_height", Range::positive("m"));
    TableReader t = require(r, "tyre");
    a.tyre.unloaded_radius = t.number("unloaded_radius", Range::positive("m"));
    a.tyre.vertical_stiffness = t.number("vertical_stiffness", Range::positive("N/m"));
    a.tyre.vertical_damping = t.number("vertical_damping", Range::non_negative("N s/m"));
    a.tyre.spin_inertia = t.number("spin_inertia", Range::positive("kg m^2"));
    a.tyre.wheel_mass = t.number("wheel_mass", Range::positive("kg"));
    // the force model, and its own keys in the sub-table named by its keyword, as its leaf
    // declares them (tyre_models.hpp); the default is the first model of the list
    const std::string model =
        t.keyword("model", vehicle::keyword_of(a.tyre.model), vehicle::tyre_model_keywords());
    vehicle::with_tyre_model(model, [&]<class Model>() {
        typename Model::Parameters parameters;
        TableReader s = require(t, Model::keyword);
        read_parameters(s, Model::parameters, parameters);
        s.finish();
        a.tyre.model = parameters;
    });
    t.finish();
    r.finish();
}

/// The tilt table's keys of [manoeuvre] (kind = "tilt_table"); angles in degrees.
void read_tilt_table(TableReader& m, vehicle::ManoeuvreConfig& mc) {
    constexpr double deg = std::numbers::pi / 180.0;
    mc.tilt_start_time = m.number("tilt_start_time", mc.tilt_start_time, Range::non_negative("s"));
    mc.tilt_rate = m.number("tilt_rate_deg_s", mc.tilt_rate / deg, Range{0.0, 10.0, true, false, "deg/s"}) * deg;
    mc.max_tilt_angle =
        m.number("max_tilt_angle_deg", mc.max_tilt_angle / deg, Range{0.0, 60.0, true, false, "deg"}) * deg;
    mc.lift_threshold = m.number("lift_threshold", mc.lift_threshold, Range{0.0, 0.5, true, false, ""});
    mc.lift_time = m.number("lift_time", mc.lift_time, Range::positive("s"));
    mc.lift_hold = m.number("lift_hold", mc.lift_hold, Range::non_negative("s"));
    mc.parking_brake_torque =
        m.number("parking_brake_torque", mc.parking_brake_torque, Range::non_negative("N m"));
    mc.srt_threshold = m.number("srt_threshold", mc.srt_threshold, Range::positive("m/s^2"));
}

/// The steady-state circle's keys of [manoeuvre] (kind = "steady_state_circle").
void read_circle(TableReader& m, vehicle::ManoeuvreConfig& mc) {
    mc.circle_radius = m.number("circle_radius", mc.circle_radius, Range::closed(10.0, 1000.0, "m"));
    mc.circle_hold = m.number("circle_hold", mc.circle_hold, Range::non_negative("s"));
    mc.lateral_acceleration_rate =
        m.number("lateral_acceleration_rate", mc.lateral_acceleration_rate, Range::positive("m/s^3"));
    mc.max_path_deviation = m.number("max_path_deviation", mc.max_path_deviation, Range::positive("m"));
    mc.gradient_range[0] = m.number("gradient_min", mc.gradient_range[0], Range::non_negative("m/s^2"));
    mc.gradient_range[1] = m.number("gradient_max", mc.gradient_range[1], Range::positive("m/s^2"));
    if (!(mc.gradient_range[1] > mc.gradient_range[0]))
        m.fail("gradient_max", "a lateral acceleration above gradient_min", fmt::format("{}", mc.gradient_range[1]));
    mc.lift_threshold = m.number("lift_threshold", mc.lift_threshold, Range{0.0, 0.5, true, false, ""});
    mc.lift_time = m.number("lift_time", mc.lift_time, Range::positive("s"));
}

/// Run the physical-consistency check and report it against the file.
void check_consistent(const TruckParameters& t, const std::filesystem::path& file) {
    try {
        vehicle::check_truck_parameters(t);
    } catch (const ScenarioError& e) {
        throw ScenarioError(fmt::format("{}: vehicle parameters: {}", file.string(), e.what()));
    }
}

}  // namespace

vehicle::TruckParameters load_truck_parameters(const std::filesystem::path& file) {
    const toml::table root = parse_toml_file(file);
    TableReader r(root, file, "");
    TruckParameters t;
    t.name = r.string("name", t.name);
    t.timestep = r.number("timestep", t.timestep, Range{0.0, 2e-3, true, false, "s"});
    t.track = r.number("track", Range::positive("m"));
    t.gravity = r.number("gravity", t.gravity, Range::positive("m/s^2"));

    TableReader frame = require(r, "frame");
    t.frame.torsion_joint = to_vec(frame.vector3("torsion_joint", to_array(t.frame.torsion_joint), Range::any("m")));
    t.frame.torsion_stiffness = frame.number("torsion_stiffness", Range::positive("N m/rad"));
    t.frame.torsion_damping = frame.number("torsion_damping", Range::non_negative("N m s/rad"));
    TableReader front = require(frame, "front");
    read_body(front, t.frame.front);
    TableReader rear = require(frame, "rear");
    read_body(rear, t.frame.rear);
    frame.finish();

    TableReader tank = require(r, "tank");
    t.tank.reference_point = to_vec(tank.vector3("reference_point", to_array(t.tank.reference_point), Range::any("m")));
    TableReader shell = require(tank, "shell");
    read_body(shell, t.tank.shell);
    TableReader cargo = require(tank, "cargo");
    read_body(cargo, t.tank.cargo);
    tank.finish();

    TableReader fa = require(r, "front_axle");
    read_axle(fa, t.front_axle);
    TableReader ra = require(r, "rear_axle");
    read_axle(ra, t.rear_axle);

    TableReader st = require(r, "steering");
    t.steering.inertia = st.number("inertia", Range::positive("kg m^2"));
    t.steering.servo_stiffness = st.number("servo_stiffness", Range::positive("N m/rad"));
    t.steering.servo_damping = st.number("servo_damping", Range::non_negative("N m s/rad"));
    t.steering.compliance_inertia = st.number("compliance_inertia", Range::positive("kg m^2"));
    t.steering.compliance_stiffness = st.number("compliance_stiffness", Range::positive("N m/rad"));
    t.steering.compliance_damping = st.number("compliance_damping", Range::non_negative("N m s/rad"));
    t.steering.max_angle = st.number("max_angle_deg", 35.0, Range{0.0, 60.0, true, false, "deg"}) *
                           std::numbers::pi / 180.0;
    st.finish();

    TableReader br = require(r, "brakes");
    t.brakes.ramp_time = br.number("ramp_time", Range::non_negative("s"));
    br.finish();

    TableReader ol = require(r, "outline");
    t.outline.width = ol.number("width", Range::positive("m"));
    t.outline.front_overhang = ol.number("front_overhang", Range::non_negative("m"));
    t.outline.rear_overhang = ol.number("rear_overhang", Range::non_negative("m"));
    ol.finish();
    // a validation option: the suspension and tyres made rigid (TruckParameters::rigid)
    const bool rigid = r.boolean("rigid", false);
    r.finish();

    check_consistent(t, file);
    return rigid ? vehicle::make_rigid(t) : t;
}

bool is_vehicle_scenario(const std::filesystem::path& scenario_file) {
    const toml::table root = parse_toml_file(scenario_file);
    return root.contains("vehicle") && root.contains("manoeuvre");
}

VehicleScenario load_vehicle_scenario(const std::filesystem::path& file) {
    const toml::table root = parse_toml_file(file);
    TableReader top(root, file, "");
    const auto output = top.table("output");
    return read_vehicle_scenario(root, file, output ? read_output(*output) : OutputConfig{});
}

VehicleScenario read_vehicle_scenario(const toml::table& root, const std::filesystem::path& file,
                                      const OutputConfig& output) {
    VehicleScenario s;
    s.file = file;
    TableReader top(root, file, "");
    if (!top.has("vehicle")) top.fail("vehicle", "a table [vehicle] with file = \"...\"", "nothing");
    if (!top.has("manoeuvre")) top.fail("manoeuvre", "a table [manoeuvre] with kind = \"...\"", "nothing");

    // [run]: only the keys the vehicle run uses (scenario::load_scenario reads the whole table)
    double duration = s.manoeuvre.time_limit;
    bool has_duration = false;
    if (auto run = top.table("run")) {
        s.name = run->string("name", s.name);
        has_duration = run->has("duration");
        duration = run->number("duration", duration, Range::positive("s"));
    }
    s.figures = output.figures;
    s.csv_precision = output.csv_precision;
    s.manoeuvre.sample_rate = samples_per_second(output, true);

    // [vehicle]: the vehicle file, optionally a user MJCF and the equivalent rigid cargo
    TableReader v = *top.table("vehicle");
    const std::filesystem::path vehicle_file = v.path("file");
    if (!std::filesystem::exists(vehicle_file))
        v.fail("file", "an existing vehicle TOML file", "'" + vehicle_file.string() + "' (not found)");
    s.vehicle_file = vehicle_file;
    s.truck = load_truck_parameters(vehicle_file);
    s.mjcf = v.optional_path("mjcf");
    if (s.mjcf && !std::filesystem::exists(*s.mjcf))
        v.fail("mjcf", "an existing MJCF file", "'" + s.mjcf->string() + "' (not found)");
    if (auto cargo = v.table("cargo")) {
        read_body(*cargo, s.truck.tank.cargo);
    }
    if (v.has("timestep")) s.truck.timestep = v.number("timestep", Range{0.0, 2e-3, true, false, "s"});
    // the vehicle file's validation option, for this scenario only
    if (v.boolean("rigid", false) && !s.truck.rigid) s.truck = vehicle::make_rigid(s.truck);
    v.finish();
    check_consistent(s.truck, file);

    // [manoeuvre]
    TableReader m = *top.table("manoeuvre");
    vehicle::ManoeuvreConfig& mc = s.manoeuvre;
    const std::string kind =
        m.keyword("kind", {"braking", "double_lane_change", "straight", "tilt_table", "steady_state_circle"});
    mc.kind = kind == "braking"               ? vehicle::ManoeuvreKind::braking
              : kind == "double_lane_change"  ? vehicle::ManoeuvreKind::double_lane_change
              : kind == "tilt_table"          ? vehicle::ManoeuvreKind::tilt_table
              : kind == "steady_state_circle" ? vehicle::ManoeuvreKind::steady_state_circle
                                              : vehicle::ManoeuvreKind::straight;
    if (mc.kind == vehicle::ManoeuvreKind::tilt_table) {
        // the truck stands: no entry speed (an entry_speed key is reported as unknown)
        mc.entry_speed = 0.0;
        read_tilt_table(m, mc);
        // long enough to reach the limit angle, unless the scenario says otherwise
        if (!has_duration)
            duration = mc.tilt_start_time + mc.max_tilt_angle / mc.tilt_rate + 2.0 * mc.lift_hold + 1.0;
    } else {
        if (m.has("entry_speed_kmh") && m.has("entry_speed"))
            m.fail("entry_speed_kmh", "either entry_speed [m/s] or entry_speed_kmh, not both", "both");
        if (m.has("entry_speed_kmh"))
            mc.entry_speed = m.number("entry_speed_kmh", Range::closed(0.0, 150.0, "km/h")) / 3.6;
        else
            mc.entry_speed = m.number("entry_speed", Range::closed(0.0, 40.0, "m/s"));
    }
    mc.time_limit = m.number("time_limit", duration, Range::positive("s"));
    mc.road_friction = m.number("road_friction", mc.road_friction, Range{0.0, 2.0, true, false, ""});
    mc.settle_time = m.number("settle_time", mc.settle_time, Range::closed(0.0, 60.0, "s"));
    if (mc.kind == vehicle::ManoeuvreKind::braking) {
        const bool explicit_torque = m.has("brake_torque_front") || m.has("brake_torque_rear");
        if (m.has("load_case") == explicit_torque)
            m.fail("load_case", "either load_case = 1..3 or brake_torque_front and brake_torque_rear",
                   explicit_torque ? "both" : "neither");
        if (explicit_torque) {
            mc.brake_torque[0] = m.number("brake_torque_front", Range::non_negative("N m"));
            mc.brake_torque[1] = m.number("brake_torque_rear", Range::non_negative("N m"));
        } else
            mc.brake_torque = vehicle::brake_load_case(static_cast<int>(m.integer("load_case", 1, 3)));
        // the brake balance: the load case's total torque with another front share (a study's
        // axis; the load cases themselves are 2/3 front)
        if (m.has("brake_front_share")) {
            if (explicit_torque)
                m.fail("brake_front_share", "brake_front_share only with load_case (the torques give the share)",
                       "brake_front_share with brake_torque_front and brake_torque_rear");
            const double share = m.number("brake_front_share", Range::closed(0.0, 1.0));
            const double total = mc.brake_torque[0] + mc.brake_torque[1];
            mc.brake_torque = {share * total, (1.0 - share) * total};
        }
        mc.brake_start_time = m.number("brake_start_time", mc.brake_start_time, Range::non_negative("s"));
        mc.standstill_speed = m.number("standstill_speed", mc.standstill_speed, Range::positive("m/s"));
    }
    if (mc.kind == vehicle::ManoeuvreKind::steady_state_circle) read_circle(m, mc);
    if (mc.kind == vehicle::ManoeuvreKind::double_lane_change) {
        mc.run_up = m.number("run_up", mc.run_up, Range::non_negative("m"));
        mc.lane_offset = m.number("lane_offset", mc.lane_offset, Range::positive("m"));
    }
    m.finish();

    // [driver] (optional)
    if (auto d = top.table("driver")) {
        vehicle::DriverParameters& dp = s.driver;
        dp.preview_distance = d->number("preview_distance", dp.preview_distance, Range::positive("m"));
        dp.proportional_gain = d->number("proportional_gain", dp.proportional_gain, Range::non_negative("rad/m"));
        dp.integral_gain = d->number("integral_gain", dp.integral_gain, Range::non_negative("rad/(m s)"));
        dp.derivative_gain = d->number("derivative_gain", dp.derivative_gain, Range::non_negative("rad s/m"));
        dp.actuator_time_constant = d->number("actuator_time_constant", dp.actuator_time_constant, Range::positive("s"));
        dp.speed_hold = d->boolean("speed_hold", dp.speed_hold);
        dp.speed_gain = d->number("speed_gain", dp.speed_gain, Range::non_negative("N m s/m"));
        dp.speed_integral_gain = d->number("speed_integral_gain", dp.speed_integral_gain, Range::non_negative("N m/m"));
        dp.max_drive_torque = d->number("max_drive_torque", dp.max_drive_torque, Range::non_negative("N m"));
        d->finish();
    }
    return s;
}

}  // namespace cargodyn::scenario
