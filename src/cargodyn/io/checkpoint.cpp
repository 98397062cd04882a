#include "cargodyn/io/checkpoint.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/io/checkpoint_format.hpp"

#include <fmt/core.h>

namespace cargodyn::io {

namespace {

const detail::CheckpointFormat granular_format{{'C', 'D', 'Y', 'N', 'C', 'K', 'P', 'T'},
                                      checkpoint_version,
                                      "checkpoint",
                                      "not a cargodyn checkpoint (bad magic)"};

}  // namespace

void write_checkpoint(std::ostream& out, const cargo::ParticleCargo& cargo,
                      const std::string& fingerprint) {
    detail::CheckpointWriter w(out, granular_format);
    w.pod(cargo.time());
    w.pod(cargo.time_step());
    w.text(fingerprint);
    const auto& p = cargo.particles();
    detail::write_particle_set(w, p);
    const auto at_build = cargo.dem().positions_at_build();
    w.array(std::vector<Vec3>(at_build.begin(), at_build.end()));
    w.array(cargo.dem().pair_history(p));
}

void write_checkpoint(const std::filesystem::path& file, const cargo::ParticleCargo& cargo,
                      const std::string& fingerprint) {
    detail::write_checkpoint_file(
        file, [&](std::ostream& out) { write_checkpoint(out, cargo, fingerprint); });
}

CargoCheckpoint read_checkpoint(const std::filesystem::path& file) {
    std::ifstream in = detail::open_checkpoint_file(file);
    return read_checkpoint(in, file.string());
}

CargoCheckpoint read_checkpoint(std::istream& in, const std::string& file) {
    detail::CheckpointReader r(in, file, granular_format);
    CargoCheckpoint c;
    c.time = r.pod<double>("time");
    c.time_step = r.pod<double>("time_step");
    c.fingerprint = r.text("fingerprint");
    c.particles = detail::read_particle_set(r);
    const std::uint64_t n = c.particles.size();
    c.positions_at_build = r.array<Vec3>("positions_at_build", n);
    c.pair_history = r.array<dem::PairHistoryEntry>("pair_history");
    detail::check_particle_ids(c.particles, file);
    return c;
}

void restore_checkpoint(cargo::ParticleCargo& cargo, CargoCheckpoint checkpoint) {
    if (checkpoint.particles.size() != cargo.particles().size())
        throw IoError(fmt::format("checkpoint has {} particles, the cargo {}",
                                  checkpoint.particles.size(), cargo.particles().size()));
    cargo.particles() = std::move(checkpoint.particles);
    cargo.restore(checkpoint.time, checkpoint.positions_at_build, checkpoint.pair_history);
}

}  // namespace cargodyn::io
