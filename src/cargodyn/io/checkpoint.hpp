// Versioned binary checkpoint of a granular cargo: particles, contact histories and time, so a
// run started from it continues exactly as an uninterrupted run would (same thread count).
#pragma once

#include "cargodyn/cargo/particle_cargo.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>

namespace cargodyn::io {

/// Format version; bump when the layout changes (readers reject other versions).
constexpr std::uint32_t checkpoint_version = 1;

struct CargoCheckpoint {
    double time = 0.0;        ///< [s]
    double time_step = 0.0;   ///< [s]
    std::string fingerprint;  ///< what the state was made from (tank, cargo, settling)
    particles::ParticleSet particles;
    std::vector<Vec3> positions_at_build;
    std::vector<dem::PairHistoryEntry> pair_history;
};

/// Write to a stream (the same bytes as the file).
void write_checkpoint(std::ostream& out, const cargo::ParticleCargo& cargo,
                      const std::string& fingerprint);
/// Read from a stream; `label` names the source in messages.
CargoCheckpoint read_checkpoint(std::istream& in, const std::string& label);

/// Write atomically (temporary file, then rename). Throws IoError.
void write_checkpoint(const std::filesystem::path& file, const cargo::ParticleCargo& cargo,
                      const std::string& fingerprint);
/// Read and validate (magic, version, sizes). Throws IoError naming the file and the problem.
CargoCheckpoint read_checkpoint(const std::filesystem::path& file);
/// Put a checkpoint's state into a cargo built for the same tank and material.
void restore_checkpoint(cargo::ParticleCargo& cargo, CargoCheckpoint checkpoint);

}  // namespace cargodyn::io
