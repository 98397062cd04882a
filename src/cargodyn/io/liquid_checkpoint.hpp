// Versioned binary checkpoint of a liquid cargo: the SPH particles, their densities, the fill's
// still surface and the time, so a settled liquid is filled once and reused (the settled-state
// cache, `cargodyn settle`, co-simulation save/restore). The rates are recomputed from the state
// on the first step after a restore (sph::SphStep::prime), so a restarted run continues from the
// same state, equal to an uninterrupted run to round-off (the gather order may differ).
#pragma once

#include "cargodyn/cargo/liquid_cargo.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>

namespace cargodyn::io {

/// Format version; bump when the layout changes (readers reject other versions).
constexpr std::uint32_t liquid_checkpoint_version = 1;

struct LiquidCheckpoint {
    double time = 0.0;        ///< [s]
    std::string fingerprint;  ///< what the state was made from (tank, liquid, settling)
    cargo::LiquidFill state;  ///< particles, densities, still surface per compartment
};

/// Write to a stream (the same bytes as the file).
void write_liquid_checkpoint(std::ostream& out, const cargo::LiquidCargo& cargo,
                             const std::string& fingerprint);
/// Read from a stream; `label` names the source in messages. Throws IoError.
LiquidCheckpoint read_liquid_checkpoint(std::istream& in, const std::string& label);

/// Write atomically (temporary file, then rename). Throws IoError.
void write_liquid_checkpoint(const std::filesystem::path& file, const cargo::LiquidCargo& cargo,
                             const std::string& fingerprint);
/// Read and validate (magic, version, sizes). Throws IoError naming the file and the problem.
LiquidCheckpoint read_liquid_checkpoint(const std::filesystem::path& file);

/// True when the stream starts with the liquid checkpoint's magic (the stream is rewound).
bool is_liquid_checkpoint(std::istream& in);

}  // namespace cargodyn::io
