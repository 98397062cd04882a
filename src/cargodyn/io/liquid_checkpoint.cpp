#include "cargodyn/io/liquid_checkpoint.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/io/checkpoint_format.hpp"

#include <fmt/core.h>

namespace cargodyn::io {

namespace {

const detail::CheckpointFormat liquid_format{
    {'C', 'D', 'Y', 'N', 'L', 'I', 'Q', 'D'}, liquid_checkpoint_version, "liquid checkpoint",
    "not a cargodyn liquid checkpoint (bad magic; a granular checkpoint for a liquid cargo?)"};

}  // namespace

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
