// Vehicle run: manoeuvre, CSV and JSON writers, figure script. (The vehicle side writes its CSV
// and JSON here, in the format its results have always had, rather than with io's CsvWriter and
// JsonValue, which came later; moving to them needs a byte-for-byte check of every result.)

#include "cargodyn/scenario/vehicle_run.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>

#include "cargodyn/core/error.hpp"
#include "cargodyn/core/tools_dir.hpp"
#include "cargodyn/vehicle/truck_mjcf.hpp"

namespace cargodyn::scenario {

namespace {

std::string read_text(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw IoError(fmt::format("{}: cannot read file", file.string()));
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::ofstream open_for_writing(const std::filesystem::path& file) {
    std::ofstream out(file);
    if (!out) throw IoError(fmt::format("{}: cannot write file", file.string()));
    return out;
}

std::string json_number(double x) { return std::isfinite(x) ? fmt::format("{:.8g}", x) : "null"; }

constexpr double degrees = 180.0 / M_PI;

std::string optional_number(const std::optional<double>& x, double scale = 1.0) {
    return x ? json_number(*x * scale) : "null";
}

/// The tilt table's results (ManoeuvreSummary's rollover fields), as the members that follow
/// "gates_passed" in summary.json.
std::string rollover_json(const vehicle::ManoeuvreSummary& s, const vehicle::ManoeuvreConfig& m) {
    std::string lifts;
    for (int i = 0; i < vehicle::wheel_count; ++i)
        lifts += fmt::format("{}\"{}\": {}", i ? ", " : "", vehicle::wheel_names[i],
                             optional_number(s.lift_angle[i], degrees));
    const bool lifted = s.last_lift_angle.has_value();
    std::string out;
    out += fmt::format(",\n  \"tilt_rate_deg_s\": {}", json_number(m.tilt_rate * degrees));
    out += fmt::format(",\n  \"max_tilt_angle_deg\": {}", json_number(m.max_tilt_angle * degrees));
    out += fmt::format(",\n  \"lift_angle_deg\": {{{}}}", lifts);
    out += fmt::format(",\n  \"first_lift_wheel\": {}",
                       s.first_lift_wheel.empty() ? "null" : "\"" + s.first_lift_wheel + "\"");
    out += fmt::format(",\n  \"first_lift_angle_deg\": {}", optional_number(s.first_lift_angle, degrees));
    out += fmt::format(",\n  \"last_lift_angle_deg\": {}", optional_number(s.last_lift_angle, degrees));
    out += fmt::format(",\n  \"static_rollover_threshold_g\": {}",
                       lifted ? json_number(s.static_rollover_threshold) : "null");
    out += fmt::format(",\n  \"srt_lateral_acceleration_m_s2\": {}",
                       lifted ? json_number(s.srt_lateral_acceleration) : "null");
    out += fmt::format(",\n  \"srt_threshold_m_s2\": {}", json_number(s.srt_threshold));
    const char* verdict = lifted       ? (s.srt_passed ? "pass" : "fail")
                          : s.srt_passed ? "pass (no rollover up to the limit angle)"
                                         : "undetermined (no rollover up to a limit angle below the threshold's)";
    out += fmt::format(",\n  \"srt_verdict\": \"{}\"", verdict);
    return out;
}

/// The steady-state circle's results, as the members that follow "gates_passed"; accelerations
/// in g of the truck's gravity g [m/s^2].
std::string circle_json(const vehicle::ManoeuvreSummary& s, const vehicle::ManoeuvreConfig& m,
                        double g) {
    std::string out;
    out += fmt::format(",\n  \"circle_radius_m\": {}", json_number(m.circle_radius));
    out += fmt::format(",\n  \"end_reason\": \"{}\"", s.end_reason);
    out += fmt::format(",\n  \"first_lift_wheel\": {}",
                       s.first_lift_wheel.empty() ? "null" : "\"" + s.first_lift_wheel + "\"");
    out += fmt::format(",\n  \"lift_lateral_acceleration_m_s2\": {}",
                       optional_number(s.first_lift_lateral_acceleration));
    out += fmt::format(",\n  \"lift_lateral_acceleration_g\": {}",
                       optional_number(s.first_lift_lateral_acceleration, 1.0 / g));
    out += fmt::format(",\n  \"roll_gradient_deg_per_g\": {}", json_number(s.roll_gradient * degrees * g));
    out += fmt::format(",\n  \"understeer_gradient_deg_per_g\": {}",
                       json_number(s.understeer_gradient * degrees * g));
    out += fmt::format(",\n  \"gradient_range_m_s2\": [{}, {}]", json_number(m.gradient_range[0]),
                       json_number(m.gradient_range[1]));
    return out;
}

}  // namespace

void write_vehicle_timeseries(const vehicle::ManoeuvreResult& result,
                              const std::filesystem::path& file, int precision) {
    std::ofstream out = open_for_writing(file);
    out << "time[s],x[m],y[m],z[m],vx[m/s],vy[m/s],speed[m/s],roll[rad],pitch[rad],yaw[rad],"
           "roll_rate[rad/s],pitch_rate[rad/s],yaw_rate[rad/s]";
    for (const char* w : vehicle::wheel_names)
        out << fmt::format(
            ",{0}_fz[N],{0}_fx[N],{0}_fy[N],{0}_fz_norm[-],{0}_spin[rad/s],{0}_spin_rel[-],"
            "{0}_slip_ratio[-],{0}_slip_angle[rad],{0}_locked[-]",
            w);
    out << ",steering_angle[rad],path_deviation[m],lateral_acceleration[m/s^2],road_tilt[rad]\n";
    const auto f = [precision](double x) { return fmt::format("{:.{}g}", x, precision); };
    for (const vehicle::Sample& s : result.samples) {
        std::string row = f(s.time);
        for (double x : {s.position.x(), s.position.y(), s.position.z(), s.velocity.x(),
                         s.velocity.y(), s.speed, s.cardan.x(), s.cardan.y(), s.cardan.z(),
                         s.cardan_rate.x(), s.cardan_rate.y(), s.cardan_rate.z()})
            row += "," + f(x);
        for (const vehicle::WheelSample& w : s.wheels) {
            for (double x : {w.normal_force, w.longitudinal_force, w.lateral_force,
                             w.normalised_normal_force, w.spin, w.relative_spin, w.slip_ratio,
                             w.slip_angle})
                row += "," + f(x);
            row += w.is_locked ? ",1" : ",0";
        }
        row += "," + f(s.steering_angle) + "," + f(s.path_deviation) + "," +
               f(s.lateral_acceleration) + "," + f(s.road_tilt) + "\n";
        out << row;
    }
    if (!out) throw IoError(fmt::format("{}: write failed", file.string()));
}

void write_vehicle_summary(const VehicleScenario& sc, const vehicle::ManoeuvreResult& result,
                           const std::filesystem::path& file, const std::string& provenance) {
    const vehicle::ManoeuvreSummary& s = result.summary;
    std::ofstream out = open_for_writing(file);
    std::string locks, gates;
    for (int i = 0; i < vehicle::wheel_count; ++i)
        locks += fmt::format("{}\"{}\": {}", i ? ", " : "", vehicle::wheel_names[i],
                             s.first_lock_time[i] ? json_number(*s.first_lock_time[i]) : "null");
    for (std::size_t i = 0; i < s.gates_hit.size(); ++i)
        gates += fmt::format("{}\"{}\"", i ? ", " : "", s.gates_hit[i]);
    const vehicle::ManoeuvreConfig& m = sc.manoeuvre;
    out << "{\n"
        << fmt::format("  \"scenario\": \"{}\",\n", sc.file.filename().string())
        << fmt::format("  \"name\": \"{}\",\n", sc.name)
        << fmt::format("  \"vehicle\": \"{}\",\n", sc.truck.name)
        << fmt::format("  \"manoeuvre\": \"{}\",\n", s.kind)
        << fmt::format("  \"entry_speed_m_s\": {},\n", json_number(s.entry_speed))
        << fmt::format("  \"road_friction\": {},\n", json_number(m.road_friction))
        << fmt::format("  \"vehicle_mass_kg\": {},\n", json_number(vehicle::total_mass(sc.truck)))
        << fmt::format("  \"cargo_mass_kg\": {},\n", json_number(sc.truck.tank.cargo.mass))
        << fmt::format("  \"brake_torque_front_Nm\": {},\n",
                       json_number(s.kind == "braking" ? m.brake_torque[0] : 0.0))
        << fmt::format("  \"brake_torque_rear_Nm\": {},\n",
                       json_number(s.kind == "braking" ? m.brake_torque[1] : 0.0))
        << fmt::format("  \"duration_s\": {},\n", json_number(s.duration))
        << fmt::format("  \"stopped\": {},\n", s.stopped ? "true" : "false")
        << fmt::format("  \"stopping_distance_m\": {},\n",
                       s.stopped ? json_number(s.stopping_distance) : "null")
        << fmt::format("  \"stopping_time_s\": {},\n", s.stopped ? json_number(s.stopping_time) : "null")
        << fmt::format("  \"mean_deceleration_m_s2\": {},\n",
                       s.stopped ? json_number(s.mean_deceleration) : "null")
        << fmt::format("  \"first_wheel_lock_time_s\": {{{}}},\n", locks)
        << fmt::format("  \"peak_roll_angle_rad\": {},\n", json_number(s.peak_roll_angle))
        << fmt::format("  \"peak_roll_angle_deg\": {},\n", json_number(s.peak_roll_angle * 180.0 / M_PI))
        << fmt::format("  \"peak_pitch_angle_rad\": {},\n", json_number(s.peak_pitch_angle))
        << fmt::format("  \"peak_load_transfer_ratio\": {{\"front\": {}, \"rear\": {}}},\n",
                       json_number(s.peak_load_transfer_ratio[0]),
                       json_number(s.peak_load_transfer_ratio[1]))
        << fmt::format("  \"peak_lateral_deviation_m\": {},\n", json_number(s.peak_lateral_deviation))
        << fmt::format("  \"peak_lateral_acceleration_m_s2\": {},\n",
                       json_number(s.peak_lateral_acceleration))
        << fmt::format("  \"gates_hit\": [{}],\n", gates)
        << fmt::format("  \"worst_gate_excursion_m\": {},\n", json_number(s.worst_gate_excursion))
        << fmt::format("  \"gates_passed\": {}", s.gates_passed ? "true" : "false")
        << (s.kind == "tilt_table" ? rollover_json(s, m) : std::string())
        << (s.kind == "steady_state_circle" ? circle_json(s, m, sc.truck.gravity) : std::string())
        << (provenance.empty() ? std::string() : fmt::format(",\n  \"provenance\": {}", provenance)) << "\n}\n";
    if (!out) throw IoError(fmt::format("{}: write failed", file.string()));
}

bool plot_vehicle_figures(const std::filesystem::path& run_dir, bool quiet) {
    const std::filesystem::path script = tools_dir() / "plot_vehicle.py";
    const std::string command = fmt::format("/usr/bin/python3 '{}' '{}'{}", script.string(),
                                            run_dir.string(), quiet ? " >/dev/null 2>&1" : "");
    const int status = std::system(command.c_str());
    if (status != 0 && !quiet)
        std::cerr << fmt::format("note: figures skipped ({} returned {})\n", script.string(), status);
    return status == 0;
}

int run_vehicle_scenario(const VehicleScenario& sc, const std::filesystem::path& run_dir,
                         bool quiet, const std::string& provenance) {
    if (!std::filesystem::is_directory(run_dir))
        throw IoError(fmt::format("{}: run directory does not exist", run_dir.string()));
    vehicle::ManoeuvreResult result;
    if (sc.mjcf) {
        vehicle::Truck truck(sc.truck, read_text(*sc.mjcf));
        result = vehicle::run_manoeuvre(truck, sc.manoeuvre, sc.driver);
    } else {
        result = vehicle::run_manoeuvre(sc.truck, sc.manoeuvre, sc.driver);
    }
    write_vehicle_timeseries(result, run_dir / "timeseries.csv", sc.csv_precision);
    write_vehicle_summary(sc, result, run_dir / "summary.json", provenance);
    {
        std::ofstream mjcf = open_for_writing(run_dir / "truck.xml");
        mjcf << (sc.mjcf ? read_text(*sc.mjcf) : vehicle::make_truck_mjcf(sc.truck));
    }
    if (sc.figures) plot_vehicle_figures(run_dir, quiet);
    return 0;
}

int run_vehicle_scenario(const std::filesystem::path& scenario_file,
                         const std::filesystem::path& run_dir, bool quiet) {
    return run_vehicle_scenario(load_vehicle_scenario(scenario_file), run_dir, quiet);
}

}  // namespace cargodyn::scenario
