#include "cargo_run.hpp"
#include "provenance.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/core/progress.hpp"
#include "cargodyn/core/tools_dir.hpp"
#include "cargodyn/io/csv_writer.hpp"
#include "cargodyn/io/json_writer.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>

namespace cargodyn::app {

namespace {

/// The columns every model writes before its own ones: time, wall wrench, energy, centre of mass.
std::vector<io::CsvColumn> leading_columns() {
    std::vector<io::CsvColumn> c{{"time", "s"}};
    for (const char* frame : {"tank", "world"}) {
        for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("force_{}_{}", frame, axis), "N"});
        for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("torque_{}_{}", frame, axis), "N m"});
    }
    c.push_back({"kinetic_energy", "J"});
    for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("cog_{}", axis), "m"});
    return c;
}

/// The columns every model writes after its own ones: the tank's motion.
std::vector<io::CsvColumn> trailing_columns() {
    std::vector<io::CsvColumn> c;
    for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("tank_position_{}", axis), "m"});
    for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("tank_acceleration_{}", axis), "m/s^2"});
    return c;
}

std::vector<io::CsvColumn> timeseries_columns(const cargo::CargoModel& cargo) {
    std::vector<io::CsvColumn> c = leading_columns();
    for (auto& column : cargo.columns()) c.push_back({std::move(column.name), std::move(column.unit)});
    for (auto& column : trailing_columns()) c.push_back(std::move(column));
    return c;
}

/// The peaks of the model's columns that have a summary key, tracked sample by sample.
struct ColumnPeaks {
    std::vector<std::string> keys;  ///< per model column; empty: no peak reported
    std::vector<double> peaks;

    explicit ColumnPeaks(const cargo::CargoModel& cargo) {
        for (const auto& column : cargo.columns()) keys.push_back(column.peak_key);
        peaks.assign(keys.size(), 0.0);
    }
    /// `values`: the model's columns of one row.
    void record(std::span<const double> values) {
        for (std::size_t k = 0; k < peaks.size(); ++k) peaks[k] = std::max(peaks[k], values[k]);
    }
    void add_to(io::JsonValue& summary) const {
        for (std::size_t k = 0; k < keys.size(); ++k)
            if (!keys[k].empty()) summary[keys[k]] = peaks[k];
    }
};

/// The world-frame force figures of summary.json, gathered sample by sample.
struct ForceStatistics {
    double peak_abs_x = 0.0;               ///< [N]
    double peak_abs_y = 0.0;               ///< [N]
    Vec3 last_quarter_sum = Vec3::Zero();  ///< summed over the samples in the last quarter [N]
    long last_quarter_samples = 0;
};

void write_summary(const scenario::Scenario& s, const cargo::SettlingFacts& settled,
                   const cargo::CargoModel& cargo, const RunReport& report, const ForceStatistics& forces,
                   const ColumnPeaks& peaks, const std::filesystem::path& file) {
    const double duration = s.run.duration;
    const double mass = cargo.properties().mass;
    Vec3 late_force = forces.last_quarter_sum;
    if (forces.last_quarter_samples > 0) late_force /= static_cast<double>(forces.last_quarter_samples);
    io::JsonValue o = io::JsonValue::object();
    o["scenario"] = s.file.string();
    o["name"] = s.run.name;
    cargo.add_summary_head(o, report.steps, duration);
    o["duration_s"] = duration;
    o["steps"] = report.steps;
    o["wall_time_s"] = report.wall_seconds;
    // a model without particles (rigid, reduced) has no particle-step
    o["us_per_particle_step"] = report.microseconds_per_particle_step > 0.0
                                    ? io::JsonValue(report.microseconds_per_particle_step)
                                    : io::JsonValue(nullptr);
    o["threads"] = s.run.threads;
    o["settling"] = io::JsonValue::Object{{"time_s", settled.time},
                                          {"converged", settled.converged},
                                          {"from_checkpoint", settled.from_checkpoint},
                                          {"from_cache", settled.from_cache}};
    o["peak_abs_force_world_x_N"] = forces.peak_abs_x;
    o["peak_abs_force_world_y_N"] = forces.peak_abs_y;
    o["mean_force_world_last_quarter_N"] = io::JsonValue::Array{late_force.x(), late_force.y(), late_force.z()};
    o["cargo_weight_N"] = mass * standard_gravity;
    peaks.add_to(o);
    cargo.add_summary_tail(o);
    o["provenance"] = provenance(s);
    io::write_json_file(file, o);
}

}  // namespace

std::filesystem::path RunFrames::next_frame(const std::string& series, const std::string& stem, double time) {
    auto it = series_.find(series);
    if (it == series_.end()) it = series_.emplace(series, Series{io::PvdIndex(dir_.path(series + ".pvd"))}).first;
    const std::string name = fmt::format("{}/{}_{:05d}.vtp", series, stem, it->second.frames++);
    const auto file = dir_.path(name);
    it->second.index.add(time, name);
    return file;
}

void FrameClock::maybe_write(const cargo::CargoModel& cargo) {
    if (every_ <= 0 || cargo.time() + 1e-12 < count_ * every_) return;
    cargo.write_frame(frames_);
    ++count_;
}

void write_settled_state(const scenario::Scenario& s, const setup::SettledCargo& settled, io::RunDirectory& dir) {
    const auto& cargo = *settled.model;
    const std::string key = setup::fingerprint(s);
    cargo.write_checkpoint(dir.path("settled.ckpt"), key);
    if (const auto* tank = cargo.tank()) io::write_mesh_vtp(dir.path("tank.vtp"), tank->vertices, tank->triangles);
    io::JsonValue o = io::JsonValue::object();
    cargo.describe_settled(o, settled.facts, key);
    io::write_json_file(dir.path("settle.json"), o);
}

RunReport run_prescribed_motion(const scenario::Scenario& s, cargo::CargoModel& cargo,
                                const cargo::SettlingFacts& facts, io::RunDirectory& dir, bool quiet) {
    const auto motion_model = setup::make_motion(*s.motion);
    const cargo::MotionFunction motion = [&](double t) { return motion_model->at(t); };
    io::CsvWriter csv(dir.path("timeseries.csv"), timeseries_columns(cargo), s.output.csv_precision);

    const double duration = s.run.duration;
    const double sample = 1.0 / scenario::samples_per_second(s.output, false);
    const auto samples = static_cast<long>(std::ceil(duration / sample - 1e-9));
    FrameClock frames(dir, s.output.frames_per_second);
    frames.maybe_write(cargo);

    ForceStatistics forces;
    ColumnPeaks peaks(cargo);
    std::vector<double> row;
    const std::size_t steps_before = cargo.steps_taken();
    const auto start = std::chrono::steady_clock::now();
    Progress progress("running " + cargo.label(), duration, quiet);

    for (long k = 1; k <= samples; ++k) {
        const double t = std::min(duration, static_cast<double>(k) * sample);
        const cargo::CargoWrench w = cargo.advance_to(t, motion);
        const TankMotion m = motion(t);
        const Vec3 cog = cargo.centre_of_gravity();

        // shared columns, the model's columns, then the tank's motion
        row.assign({t,
                    w.tank.force.x(), w.tank.force.y(), w.tank.force.z(),
                    w.tank.torque.x(), w.tank.torque.y(), w.tank.torque.z(),
                    w.world.force.x(), w.world.force.y(), w.world.force.z(),
                    w.world.torque.x(), w.world.torque.y(), w.world.torque.z(),
                    cargo.kinetic_energy(), cog.x(), cog.y(), cog.z()});
        const std::size_t model_begin = row.size();
        cargo.sample(row);
        peaks.record(std::span<const double>(row).subspan(model_begin));
        row.insert(row.end(), {m.position.x(), m.position.y(), m.position.z(),
                               m.acceleration.x(), m.acceleration.y(), m.acceleration.z()});
        csv.write_row(row);

        forces.peak_abs_x = std::max(forces.peak_abs_x, std::abs(w.world.force.x()));
        forces.peak_abs_y = std::max(forces.peak_abs_y, std::abs(w.world.force.y()));
        if (t >= 0.75 * duration) forces.last_quarter_sum += w.world.force, ++forces.last_quarter_samples;
        frames.maybe_write(cargo);
        progress.update(t);
    }
    progress.finish();
    csv.flush();

    RunReport report;
    report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.steps = cargo.steps_taken() - steps_before;
    const double particle_steps = static_cast<double>(report.steps) * static_cast<double>(cargo.properties().particles);
    report.microseconds_per_particle_step = particle_steps > 0 ? report.wall_seconds / particle_steps * 1e6 : 0.0;
    cargo.write_checkpoint(dir.path("final.ckpt"), setup::fingerprint(s));

    write_summary(s, facts, cargo, report, forces, peaks, dir.path("summary.json"));
    return report;
}

bool draw_figures(const std::filesystem::path& run_dir, bool quiet) {
    const std::string script = (tools_dir() / "plot_cargo.py").string();
    const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string command = fmt::format("{} '{}' '{}'{}", python, script, run_dir.string(),
                                            quiet ? " >/dev/null 2>&1" : "");
    return std::system(command.c_str()) == 0;
}

std::filesystem::path keep_failed_run(io::RunDirectory& dir, const std::string& error) {
    const std::filesystem::path failed = dir.target().string() + ".failed";
    std::error_code ec;
    {
        std::ofstream out(dir.temporary() / "error.txt");
        out << error << "\n";
    }
    std::filesystem::remove_all(failed, ec);
    std::filesystem::rename(dir.temporary(), failed, ec);
    return ec ? dir.temporary() : failed;
}

}  // namespace cargodyn::app
