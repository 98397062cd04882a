#include "cargodyn/io/liquid_checkpoint.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/io/checkpoint_format.hpp"

#include <fmt/core.h>

namespace cargodyn::io {

namespace {

const detail::CheckpointFormat liquid_format{
    {'C', 'D', 'Y', 'N', 'L', 'I', 'Q', 'D'}, liquid_checkpoint_version, "liquid checkpoint",
    "not a cargodyn liquid checkpoint (bad magic; a granular checkpoint for a liquid cargo?)"};

const detail::CheckpointFormat step_memory_format{
    {'C', 'D', 'Y', 'N', 'S', 'T', 'E', 'P'}, 1, "SPH step memory",
    "not the SPH step memory of a liquid co-simulation state (bad magic)"};

}  // namespace

void write_step_memory(std::ostream& out, const sph::StepMemory& memory) {
    detail::CheckpointWriter w(out, step_memory_format);
    w.array(memory.acceleration);
    w.array(memory.density_rate);
    w.pod(memory.wall_wrench.force);
    w.pod(memory.wall_wrench.torque);
    w.pod(memory.stable_time_step);
    w.array(memory.built_positions);
}

sph::StepMemory read_step_memory(std::istream& in, const std::string& label,
                                 std::uint64_t particles) {
    detail::CheckpointReader r(in, label, step_memory_format);
    sph::StepMemory m;
    // empty before the first step: nothing evaluated yet
    m.acceleration = r.array<Vec3>("acceleration");
    const std::uint64_t n = m.acceleration.empty() ? 0 : particles;
    if (m.acceleration.size() != n) r.fail("acceleration");
    m.density_rate = r.array<double>("density_rate", n);
    m.wall_wrench.force = r.pod<Vec3>("wall force");
    m.wall_wrench.torque = r.pod<Vec3>("wall torque");
    m.stable_time_step = r.pod<double>("stable_time_step");
    if (n > 0 && !(m.stable_time_step > 0.0))
        throw IoError(fmt::format("{}: step memory's time step {} not positive", label,
                                  m.stable_time_step));
    m.built_positions = r.array<Vec3>("built_positions", n);
    return m;
}

void write_liquid_checkpoint(std::ostream& out, const cargo::LiquidCargo& cargo,
                             const std::string& fingerprint) {
    detail::CheckpointWriter w(out, liquid_format);
    w.pod(cargo.time());
    w.text(fingerprint);
    detail::write_particle_set(w, cargo.particles());
    w.array(cargo.fluid().density);
    w.array(cargo.fill_surface_height());
}

void write_liquid_checkpoint(const std::filesystem::path& file, const cargo::LiquidCargo& cargo,
                             const std::string& fingerprint) {
    detail::write_checkpoint_file(
        file, [&](std::ostream& out) { write_liquid_checkpoint(out, cargo, fingerprint); });
}

bool is_liquid_checkpoint(std::istream& in) { return detail::has_magic(in, liquid_format); }

LiquidCheckpoint read_liquid_checkpoint(std::istream& in, const std::string& label) {
    detail::CheckpointReader r(in, label, liquid_format);
    LiquidCheckpoint c;
    c.time = r.pod<double>("time");
    c.fingerprint = r.text("fingerprint");
    c.state.particles = detail::read_particle_set(r);
    const std::uint64_t n = c.state.particles.size();
    c.state.fluid.density = r.array<double>("density", n);
    c.state.surface_height = r.array<double>("surface_height");
    detail::check_particle_ids(c.state.particles, label);
    for (double rho : c.state.fluid.density)
        if (!(rho > 0.0))
            throw IoError(fmt::format("{}: checkpoint density {} not positive", label, rho));
    return c;
}

LiquidCheckpoint read_liquid_checkpoint(const std::filesystem::path& file) {
    std::ifstream in = detail::open_checkpoint_file(file);
    return read_liquid_checkpoint(in, file.string());
}

}  // namespace cargodyn::io
