#include "liquid_run.hpp"

#include "cargodyn/io/liquid_checkpoint.hpp"
#include "cargodyn/io/vtk_writer.hpp"
#include "cargodyn/sph/free_surface.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

namespace cargodyn::app {

namespace {

double max_density_deviation(const cargo::LiquidCargo& cargo) {
    const double rho0 = cargo.sph().config().density;
    double d = 0.0;
    for (double rho : cargo.fluid().density) d = std::max(d, std::abs(rho / rho0 - 1.0));
    return d;
}

/// A liquid cargo (SPH) in the prescribed-motion run: density-deviation and time-step columns,
/// particle and free-surface frames, the liquid checkpoint.
class LiquidRun final : public PrescribedMotionCargo {
public:
    LiquidRun(cargo::LiquidCargo& cargo, io::RunDirectory& dir) : cargo_(cargo), frames_(dir) {}

    const particles::ParticleSet& particles() const override { return cargo_.particles(); }
    std::size_t steps_taken() const override { return cargo_.steps_taken(); }
    std::string progress_label() const override {
        return fmt::format("running {} SPH particles", cargo_.particles().size());
    }
    std::vector<io::CsvColumn> model_columns() const override {
        return {{"max_density_deviation", ""}, {"time_step", "s"}};
    }

    SampleWrench advance(double t, const cargo::MotionFunction& motion) override {
        SampleWrench w;
        w.tank = cargo_.advance(t, motion, 0.0, &w.world);
        return w;
    }
    void record_sample(std::vector<double>& row) override {
        const double deviation = max_density_deviation(cargo_);
        row.push_back(deviation);
        row.push_back(cargo_.last_time_step());
        peak_deviation_ = std::max(peak_deviation_, deviation);
    }
    void write_frame() override { frames_.write(cargo_); }
    void write_checkpoint(const std::filesystem::path& file,
                          const std::string& fingerprint) const override {
        io::write_liquid_checkpoint(file, cargo_, fingerprint);
    }

    void add_summary_head(io::JsonValue& o, const RunReport& report,
                          double duration) const override {
        o["cargo_model"] = "liquid";
        o["particles"] = cargo_.particles().size();
        o["boundary_particles"] = cargo_.sph().boundary().size();
        o["cargo_mass_kg"] = particles::total_mass(cargo_.particles());
        o["mean_time_step_s"] = report.steps > 0 ? duration / static_cast<double>(report.steps) : 0.0;
    }
    void add_summary_tail(io::JsonValue& o) const override {
        o["max_density_deviation"] = peak_deviation_;
        o["stage_shares"] = stage_shares<sph::Stage>(cargo_.sph());
    }

private:
    cargo::LiquidCargo& cargo_;
    LiquidFrames frames_;
    double peak_deviation_ = 0.0;  ///< [-]
};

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
    LiquidRun cargo(*settled.liquid, dir);
    return run_prescribed_motion(s, settled, cargo, dir, quiet);
}

}  // namespace cargodyn::app
