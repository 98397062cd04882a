#include "cargo_run.hpp"

#include "liquid_run.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/core/progress.hpp"
#include "cargodyn/io/checkpoint.hpp"
#include "cargodyn/io/csv_writer.hpp"
#include "cargodyn/io/json_writer.hpp"
#include "cargodyn/io/vtk_writer.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>

namespace cargodyn::app {

namespace {

std::vector<io::CsvColumn> timeseries_columns() {
    std::vector<io::CsvColumn> c{{"time", "s"}};
    for (const char* frame : {"tank", "world"}) {
        for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("force_{}_{}", frame, axis), "N"});
        for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("torque_{}_{}", frame, axis), "N m"});
    }
    c.push_back({"kinetic_energy", "J"});
    for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("cog_{}", axis), "m"});
    c.push_back({"max_overlap", "m"});
    c.push_back({"contacts", ""});
    for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("tank_position_{}", axis), "m"});
    for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("tank_acceleration_{}", axis), "m/s^2"});
    return c;
}

void write_frame(io::RunDirectory& dir, io::PvdIndex& pvd, const cargo::ParticleCargo& cargo,
                 int index) {
    const auto& p = cargo.particles();
    const std::string name = fmt::format("particles/frame_{:05d}.vtp", index);
    std::vector<std::uint64_t> id(p.id.begin(), p.id.end());
    io::write_particles_vtp(dir.path(name), p.x, p.radius, p.v, id);
    pvd.add(cargo.time(), name);
}

io::JsonValue stage_shares(const dem::DemStep& dem) {
    io::JsonValue shares = io::JsonValue::object();
    double total = 0.0;
    for (double s : dem.stage_seconds()) total += s;
    for (int k = 0; k < static_cast<int>(dem::Stage::count); ++k)
        shares[dem::stage_name(static_cast<dem::Stage>(k))] =
            total > 0 ? dem.stage_seconds()[k] / total : 0.0;
    return shares;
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
    auto& cargo = *settled.cargo;
    const auto motion_model = make_motion(*s.motion);
    const auto motion = [&](double t) { return motion_model->at(t); };
    io::CsvWriter csv(dir.path("timeseries.csv"), timeseries_columns(), s.output.csv_precision);
    io::PvdIndex pvd(dir.path("particles.pvd"));

    const double duration = s.run.duration;
    const double sample = 1.0 / s.output.samples_per_second;
    const double frame_every = s.output.frames_per_second > 0 ? 1.0 / s.output.frames_per_second : 0.0;
    const auto samples = static_cast<long>(std::ceil(duration / sample - 1e-9));
    int frame = 0;
    if (frame_every > 0) write_frame(dir, pvd, cargo, frame++);

    double peak_force_x = 0.0, peak_force_y = 0.0, peak_max_overlap = 0.0;
    Vec3 late_force = Vec3::Zero();
    long late_samples = 0;
    const std::size_t steps_before = cargo.steps_taken();
    const auto start = std::chrono::steady_clock::now();
    Progress progress(fmt::format("running {} particles", cargo.particles().size()), duration, quiet);

    for (long k = 1; k <= samples; ++k) {
        const double t = std::min(duration, static_cast<double>(k) * sample);
        const Wrench w_tank = cargo.advance(t, motion);
        const TankMotion m = motion(t);
        const Wrench w_world = rotate(m.rotation_tank_to_world, w_tank);
        const auto& p = cargo.particles();
        const Vec3 cog = particles::centre_of_mass(p);
        const double row[] = {t,
                              w_tank.force.x(), w_tank.force.y(), w_tank.force.z(),
                              w_tank.torque.x(), w_tank.torque.y(), w_tank.torque.z(),
                              w_world.force.x(), w_world.force.y(), w_world.force.z(),
                              w_world.torque.x(), w_world.torque.y(), w_world.torque.z(),
                              particles::kinetic_energy(p), cog.x(), cog.y(), cog.z(),
                              cargo.dem().max_overlap(),
                              static_cast<double>(cargo.dem().contact_count()),
                              m.position.x(), m.position.y(), m.position.z(),
                              m.acceleration.x(), m.acceleration.y(), m.acceleration.z()};
        csv.write_row(row);
        peak_force_x = std::max(peak_force_x, std::abs(w_world.force.x()));
        peak_force_y = std::max(peak_force_y, std::abs(w_world.force.y()));
        peak_max_overlap = std::max(peak_max_overlap, cargo.dem().max_overlap());
        if (t >= 0.75 * duration) late_force += w_world.force, ++late_samples;
        if (frame_every > 0 && t + 1e-12 >= frame * frame_every) write_frame(dir, pvd, cargo, frame++);
        progress.update(t);
    }
    progress.finish();
    csv.flush();

    RunReport report;
    report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.steps = cargo.steps_taken() - steps_before;
    const double particle_steps = static_cast<double>(report.steps) * cargo.particles().size();
    report.microseconds_per_particle_step = particle_steps > 0 ? report.wall_seconds / particle_steps * 1e6 : 0.0;
    io::write_checkpoint(dir.path("final.ckpt"), cargo, fingerprint(s));

    const auto& p = cargo.particles();
    const double mass = particles::total_mass(p);
    if (late_samples > 0) late_force /= static_cast<double>(late_samples);
    io::JsonValue o = io::JsonValue::object();
    o["scenario"] = s.file.string();
    o["name"] = s.run.name;
    o["particles"] = p.size();
    o["cargo_mass_kg"] = mass;
    o["time_step_s"] = cargo.time_step();
    o["duration_s"] = duration;
    o["steps"] = report.steps;
    o["wall_time_s"] = report.wall_seconds;
    o["us_per_particle_step"] = report.microseconds_per_particle_step;
    o["threads"] = s.run.threads;
    o["settling"] = io::JsonValue::Object{{"time_s", settled.settling.time},
                                          {"converged", settled.settling.converged},
                                          {"from_checkpoint", settled.from_checkpoint},
                                          {"from_cache", settled.from_cache}};
    o["peak_abs_force_world_x_N"] = peak_force_x;
    o["peak_abs_force_world_y_N"] = peak_force_y;
    o["mean_force_world_last_quarter_N"] = io::JsonValue::Array{late_force.x(), late_force.y(), late_force.z()};
    o["cargo_weight_N"] = mass * standard_gravity;
    o["max_overlap_m"] = peak_max_overlap;
    o["stage_shares"] = stage_shares(cargo.dem());
    io::write_json_file(dir.path("summary.json"), o);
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
