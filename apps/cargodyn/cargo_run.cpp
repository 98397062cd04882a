#include "cargo_run.hpp"

#include "liquid_run.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/core/progress.hpp"
#include "cargodyn/io/checkpoint.hpp"
#include "cargodyn/io/vtk_writer.hpp"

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

std::vector<io::CsvColumn> timeseries_columns(const PrescribedMotionCargo& cargo) {
    std::vector<io::CsvColumn> c = leading_columns();
    for (auto& column : cargo.model_columns()) c.push_back(std::move(column));
    for (auto& column : trailing_columns()) c.push_back(std::move(column));
    return c;
}

/// A granular cargo (DEM) in the prescribed-motion run: overlap and contact columns, particle
/// frames, the granular checkpoint.
class GranularRun final : public PrescribedMotionCargo {
public:
    GranularRun(cargo::ParticleCargo& cargo, io::RunDirectory& dir)
        : cargo_(cargo), dir_(dir), pvd_(dir.path("particles.pvd")) {}

    const particles::ParticleSet& particles() const override { return cargo_.particles(); }
    std::size_t steps_taken() const override { return cargo_.steps_taken(); }
    std::string progress_label() const override {
        return fmt::format("running {} particles", cargo_.particles().size());
    }
    std::vector<io::CsvColumn> model_columns() const override {
        return {{"max_overlap", "m"}, {"contacts", ""}};
    }

    SampleWrench advance(double t, const cargo::MotionFunction& motion) override {
        const Wrench w_tank = cargo_.advance(t, motion);
        return {w_tank, rotate(motion(t).rotation_tank_to_world, w_tank)};
    }
    void record_sample(std::vector<double>& row) override {
        row.push_back(cargo_.dem().max_overlap());
        row.push_back(static_cast<double>(cargo_.dem().contact_count()));
        peak_max_overlap_ = std::max(peak_max_overlap_, cargo_.dem().max_overlap());
    }
    void write_frame() override {
        const auto& p = cargo_.particles();
        const std::string name = fmt::format("particles/frame_{:05d}.vtp", frame_++);
        std::vector<std::uint64_t> id(p.id.begin(), p.id.end());
        io::write_particles_vtp(dir_.path(name), p.x, p.radius, p.v, id);
        pvd_.add(cargo_.time(), name);
    }
    void write_checkpoint(const std::filesystem::path& file,
                          const std::string& fingerprint) const override {
        io::write_checkpoint(file, cargo_, fingerprint);
    }

    void add_summary_head(io::JsonValue& o, const RunReport&, double) const override {
        o["particles"] = cargo_.particles().size();
        o["cargo_mass_kg"] = particles::total_mass(cargo_.particles());
        o["time_step_s"] = cargo_.time_step();
    }
    void add_summary_tail(io::JsonValue& o) const override {
        o["max_overlap_m"] = peak_max_overlap_;
        o["stage_shares"] = stage_shares<dem::Stage>(cargo_.dem());
    }

private:
    cargo::ParticleCargo& cargo_;
    io::RunDirectory& dir_;
    io::PvdIndex pvd_;
    int frame_ = 0;
    double peak_max_overlap_ = 0.0;  ///< [m]
};

/// The world-frame force figures of summary.json, gathered sample by sample.
struct ForceStatistics {
    double peak_abs_x = 0.0;               ///< [N]
    double peak_abs_y = 0.0;               ///< [N]
    Vec3 last_quarter_sum = Vec3::Zero();  ///< summed over the samples in the last quarter [N]
    long last_quarter_samples = 0;
};

void write_summary(const scenario::Scenario& s, const SettledCargo& settled,
                   const PrescribedMotionCargo& cargo, const RunReport& report,
                   const ForceStatistics& forces, const std::filesystem::path& file) {
    const double duration = s.run.duration;
    const double mass = particles::total_mass(cargo.particles());
    Vec3 late_force = forces.last_quarter_sum;
    if (forces.last_quarter_samples > 0) late_force /= static_cast<double>(forces.last_quarter_samples);
    io::JsonValue o = io::JsonValue::object();
    o["scenario"] = s.file.string();
    o["name"] = s.run.name;
    cargo.add_summary_head(o, report, duration);
    o["duration_s"] = duration;
    o["steps"] = report.steps;
    o["wall_time_s"] = report.wall_seconds;
    o["us_per_particle_step"] = report.microseconds_per_particle_step;
    o["threads"] = s.run.threads;
    o["settling"] = io::JsonValue::Object{{"time_s", settled.settling.time},
                                          {"converged", settled.settling.converged},
                                          {"from_checkpoint", settled.from_checkpoint},
                                          {"from_cache", settled.from_cache}};
    o["peak_abs_force_world_x_N"] = forces.peak_abs_x;
    o["peak_abs_force_world_y_N"] = forces.peak_abs_y;
    o["mean_force_world_last_quarter_N"] = io::JsonValue::Array{late_force.x(), late_force.y(), late_force.z()};
    o["cargo_weight_N"] = mass * standard_gravity;
    cargo.add_summary_tail(o);
    io::write_json_file(file, o);
}

}  // namespace

void write_settled_state(const scenario::Scenario& s, const SettledCargo& settled,
                         io::RunDirectory& dir) {
    if (settled.liquid) return write_settled_liquid(s, settled, dir);
    const auto& cargo = *settled.cargo;
    io::write_checkpoint(dir.path("settled.ckpt"), cargo, fingerprint(s));
    io::write_mesh_vtp(dir.path("tank.vtp"), cargo.tank().vertices, cargo.tank().triangles);
    const auto& p = cargo.particles();
    const Vec3 cog = particles::centre_of_mass(p);
    const Mat3 inertia = particles::inertia_tensor(p, cog);
    io::JsonValue o = io::JsonValue::object();
    o["particles"] = p.size();
    o["mass_kg"] = particles::total_mass(p);
    o["cog_m"] = io::JsonValue::Array{cog.x(), cog.y(), cog.z()};
    io::JsonValue::Array rows;
    for (int r = 0; r < 3; ++r) rows.push_back(io::JsonValue::Array{inertia(r, 0), inertia(r, 1), inertia(r, 2)});
    o["inertia_about_cog_kg_m2"] = std::move(rows);
    o["time_step_s"] = cargo.time_step();
    o["from_checkpoint"] = settled.from_checkpoint;
    o["from_cache"] = settled.from_cache;
    o["settling_time_s"] = settled.settling.time;
    o["settling_converged"] = settled.settling.converged;
    o["settling_kinetic_energy_J"] = settled.settling.kinetic_energy;
    o["max_overlap_m"] = cargo.dem().max_overlap();
    o["fingerprint"] = fingerprint(s);
    io::write_json_file(dir.path("settle.json"), o);
}

RunReport run_prescribed_motion(const scenario::Scenario& s, SettledCargo& settled,
                                io::RunDirectory& dir, bool quiet) {
    if (settled.liquid) return run_liquid_prescribed_motion(s, settled, dir, quiet);
    GranularRun cargo(*settled.cargo, dir);
    return run_prescribed_motion(s, settled, cargo, dir, quiet);
}

RunReport run_prescribed_motion(const scenario::Scenario& s, const SettledCargo& settled,
                                PrescribedMotionCargo& cargo, io::RunDirectory& dir, bool quiet) {
    const auto motion_model = make_motion(*s.motion);
    const cargo::MotionFunction motion = [&](double t) { return motion_model->at(t); };
    io::CsvWriter csv(dir.path("timeseries.csv"), timeseries_columns(cargo), s.output.csv_precision);

    const double duration = s.run.duration;
    const double sample = 1.0 / s.output.samples_per_second;
    const double frame_every = s.output.frames_per_second > 0 ? 1.0 / s.output.frames_per_second : 0.0;
    const auto samples = static_cast<long>(std::ceil(duration / sample - 1e-9));
    int frame = 0;
    const auto write_frame = [&] {
        cargo.write_frame();
        ++frame;
    };
    if (frame_every > 0) write_frame();

    ForceStatistics forces;
    std::vector<double> row;
    const std::size_t steps_before = cargo.steps_taken();
    const auto start = std::chrono::steady_clock::now();
    Progress progress(cargo.progress_label(), duration, quiet);

    for (long k = 1; k <= samples; ++k) {
        const double t = std::min(duration, static_cast<double>(k) * sample);
        const SampleWrench w = cargo.advance(t, motion);
        const TankMotion m = motion(t);
        const auto& p = cargo.particles();
        const Vec3 cog = particles::centre_of_mass(p);

        // shared columns, the model's columns, then the tank's motion
        row.assign({t,
                    w.tank.force.x(), w.tank.force.y(), w.tank.force.z(),
                    w.tank.torque.x(), w.tank.torque.y(), w.tank.torque.z(),
                    w.world.force.x(), w.world.force.y(), w.world.force.z(),
                    w.world.torque.x(), w.world.torque.y(), w.world.torque.z(),
                    particles::kinetic_energy(p), cog.x(), cog.y(), cog.z()});
        cargo.record_sample(row);
        row.insert(row.end(), {m.position.x(), m.position.y(), m.position.z(),
                               m.acceleration.x(), m.acceleration.y(), m.acceleration.z()});
        csv.write_row(row);

        forces.peak_abs_x = std::max(forces.peak_abs_x, std::abs(w.world.force.x()));
        forces.peak_abs_y = std::max(forces.peak_abs_y, std::abs(w.world.force.y()));
        if (t >= 0.75 * duration) forces.last_quarter_sum += w.world.force, ++forces.last_quarter_samples;
        if (frame_every > 0 && t + 1e-12 >= frame * frame_every) write_frame();
        progress.update(t);
    }
    progress.finish();
    csv.flush();

    RunReport report;
    report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.steps = cargo.steps_taken() - steps_before;
    const double particle_steps = static_cast<double>(report.steps) * cargo.particles().size();
    report.microseconds_per_particle_step = particle_steps > 0 ? report.wall_seconds / particle_steps * 1e6 : 0.0;
    cargo.write_checkpoint(dir.path("final.ckpt"), fingerprint(s));

    write_summary(s, settled, cargo, report, forces, dir.path("summary.json"));
    return report;
}

bool draw_figures(const std::filesystem::path& run_dir, bool quiet) {
    const std::string script = std::string(CARGODYN_TOOLS_DIR) + "/plot_cargo.py";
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
