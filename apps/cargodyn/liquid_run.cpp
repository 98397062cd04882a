#include "liquid_run.hpp"

#include "cargodyn/core/progress.hpp"
#include "cargodyn/io/csv_writer.hpp"
#include "cargodyn/io/json_writer.hpp"
#include "cargodyn/io/liquid_checkpoint.hpp"
#include "cargodyn/io/vtk_writer.hpp"
#include "cargodyn/sph/free_surface.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace cargodyn::app {

namespace {

std::vector<io::CsvColumn> liquid_columns() {
    std::vector<io::CsvColumn> c{{"time", "s"}};
    for (const char* frame : {"tank", "world"}) {
        for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("force_{}_{}", frame, axis), "N"});
        for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("torque_{}_{}", frame, axis), "N m"});
    }
    c.push_back({"kinetic_energy", "J"});
    for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("cog_{}", axis), "m"});
    c.push_back({"max_density_deviation", ""});
    c.push_back({"time_step", "s"});
    for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("tank_position_{}", axis), "m"});
    for (const char* axis : {"x", "y", "z"}) c.push_back({fmt::format("tank_acceleration_{}", axis), "m/s^2"});
    return c;
}

double max_density_deviation(const cargo::LiquidCargo& cargo) {
    const double rho0 = cargo.sph().config().density;
    double d = 0.0;
    for (double rho : cargo.fluid().density) d = std::max(d, std::abs(rho / rho0 - 1.0));
    return d;
}

io::JsonValue stage_shares(const sph::SphStep& step) {
    io::JsonValue shares = io::JsonValue::object();
    double total = 0.0;
    for (double s : step.stage_seconds()) total += s;
    for (int k = 0; k < static_cast<int>(sph::Stage::count); ++k)
        shares[sph::stage_name(static_cast<sph::Stage>(k))] =
            total > 0 ? step.stage_seconds()[k] / total : 0.0;
    return shares;
}

}  // namespace

LiquidFrames::LiquidFrames(io::RunDirectory& dir)
    : dir_(dir), particles_(dir.path("particles.pvd")), surface_(dir.path("surface.pvd")) {}

void LiquidFrames::write(const cargo::LiquidCargo& cargo) {
    const int index = frame_++;
    const auto& p = cargo.particles();
    const auto& eos = cargo.sph().equation_of_state();
    std::vector<double> pressure(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) pressure[i] = eos.pressure(cargo.fluid().density[i]);
    const io::VtkPointScalar extra[] = {{"density", cargo.fluid().density}, {"pressure", pressure}};
    const std::string name = fmt::format("particles/frame_{:05d}.vtp", index);
    std::vector<std::uint64_t> id(p.id.begin(), p.id.end());
    // radius: half the spacing, the size of the volume a particle stands for
    const std::vector<double> radius(p.size(), 0.5 * cargo.sph().config().spacing);
    io::write_particles_vtp(dir_.path(name), p.x, radius, p.v, id, extra);
    particles_.add(cargo.time(), name);
    if (!sph::free_surface_available()) return;
    sph::SurfaceOptions options;
    options.spacing = cargo.sph().config().spacing;
    const sph::SurfaceMesh surface = sph::extract_free_surface(p.x, options);
    const std::string surface_name = fmt::format("surface/surface_{:05d}.vtp", index);
    io::write_mesh_vtp(dir_.path(surface_name), surface.vertices, surface.triangles);
    surface_.add(cargo.time(), surface_name);
}

void write_settled_liquid(const scenario::Scenario& s, const SettledCargo& settled,
                          io::RunDirectory& dir) {
    const auto& cargo = *settled.liquid;
    io::write_liquid_checkpoint(dir.path("settled.ckpt"), cargo, fingerprint(s));
    io::write_mesh_vtp(dir.path("tank.vtp"), cargo.tank().vertices, cargo.tank().triangles);
    const auto& p = cargo.particles();
    const Vec3 cog = particles::centre_of_mass(p);
    io::JsonValue o = io::JsonValue::object();
    o["cargo_model"] = "liquid";
    o["particles"] = p.size();
    o["boundary_particles"] = cargo.sph().boundary().size();
    o["mass_kg"] = particles::total_mass(p);
    o["cog_m"] = io::JsonValue::Array{cog.x(), cog.y(), cog.z()};
    io::JsonValue::Array surface;
    for (double z : cargo.fill_surface_height()) surface.push_back(z);
    o["fill_surface_height_m"] = std::move(surface);
    o["spacing_m"] = cargo.sph().config().spacing;
    o["from_checkpoint"] = settled.from_checkpoint;
    o["from_cache"] = settled.from_cache;
    o["settling_time_s"] = settled.settling.time;
    o["settling_converged"] = settled.settling.converged;
    o["settling_kinetic_energy_J"] = settled.settling.kinetic_energy;
    o["max_density_deviation"] = max_density_deviation(cargo);
    o["fingerprint"] = fingerprint(s);
    io::write_json_file(dir.path("settle.json"), o);
}

RunReport run_liquid_prescribed_motion(const scenario::Scenario& s, SettledCargo& settled,
                                       io::RunDirectory& dir, bool quiet) {
    auto& cargo = *settled.liquid;
    const auto motion_model = make_motion(*s.motion);
    const auto motion = [&](double t) { return motion_model->at(t); };
    io::CsvWriter csv(dir.path("timeseries.csv"), liquid_columns(), s.output.csv_precision);
    LiquidFrames frames(dir);

    const double duration = s.run.duration;
    const double sample = 1.0 / s.output.samples_per_second;
    const double frame_every = s.output.frames_per_second > 0 ? 1.0 / s.output.frames_per_second : 0.0;
    const auto samples = static_cast<long>(std::ceil(duration / sample - 1e-9));
    if (frame_every > 0) frames.write(cargo);

    double peak_force_x = 0.0, peak_force_y = 0.0, peak_deviation = 0.0;
    Vec3 late_force = Vec3::Zero();
    long late_samples = 0;
    const std::size_t steps_before = cargo.steps_taken();
    const auto start = std::chrono::steady_clock::now();
    Progress progress(fmt::format("running {} SPH particles", cargo.particles().size()), duration, quiet);

    for (long k = 1; k <= samples; ++k) {
        const double t = std::min(duration, static_cast<double>(k) * sample);
        Wrench w_world;
        const Wrench w_tank = cargo.advance(t, motion, 0.0, &w_world);
        const TankMotion m = motion(t);
        const auto& p = cargo.particles();
        const Vec3 cog = particles::centre_of_mass(p);
        const double deviation = max_density_deviation(cargo);
        const double row[] = {t,
                              w_tank.force.x(), w_tank.force.y(), w_tank.force.z(),
                              w_tank.torque.x(), w_tank.torque.y(), w_tank.torque.z(),
                              w_world.force.x(), w_world.force.y(), w_world.force.z(),
                              w_world.torque.x(), w_world.torque.y(), w_world.torque.z(),
                              particles::kinetic_energy(p), cog.x(), cog.y(), cog.z(),
                              deviation, cargo.last_time_step(),
                              m.position.x(), m.position.y(), m.position.z(),
                              m.acceleration.x(), m.acceleration.y(), m.acceleration.z()};
        csv.write_row(row);
        peak_force_x = std::max(peak_force_x, std::abs(w_world.force.x()));
        peak_force_y = std::max(peak_force_y, std::abs(w_world.force.y()));
        peak_deviation = std::max(peak_deviation, deviation);
        if (t >= 0.75 * duration) late_force += w_world.force, ++late_samples;
        if (frame_every > 0 && t + 1e-12 >= frames.frames() * frame_every) frames.write(cargo);
        progress.update(t);
    }
    progress.finish();
    csv.flush();

    RunReport report;
    report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.steps = cargo.steps_taken() - steps_before;
    const double particle_steps = static_cast<double>(report.steps) * cargo.particles().size();
    report.microseconds_per_particle_step = particle_steps > 0 ? report.wall_seconds / particle_steps * 1e6 : 0.0;
    io::write_liquid_checkpoint(dir.path("final.ckpt"), cargo, fingerprint(s));

    const auto& p = cargo.particles();
    const double mass = particles::total_mass(p);
    if (late_samples > 0) late_force /= static_cast<double>(late_samples);
    io::JsonValue o = io::JsonValue::object();
    o["scenario"] = s.file.string();
    o["name"] = s.run.name;
    o["cargo_model"] = "liquid";
    o["particles"] = p.size();
    o["boundary_particles"] = cargo.sph().boundary().size();
    o["cargo_mass_kg"] = mass;
    o["mean_time_step_s"] = report.steps > 0 ? duration / static_cast<double>(report.steps) : 0.0;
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
    o["max_density_deviation"] = peak_deviation;
    o["stage_shares"] = stage_shares(cargo.sph());
    io::write_json_file(dir.path("summary.json"), o);
    return report;
}

}  // namespace cargodyn::app
