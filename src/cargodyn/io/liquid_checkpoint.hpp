// Versioned binary checkpoint of a liquid cargo: the SPH particles, their densities, the fill's
// still surface and the time, so a settled liquid is filled once and reused (the settled-state
// cache, `cargodyn settle`, co-simulation save/restore). The rates are recomputed from the state
// on the first step after a read (sph::SphStep::prime), so a run restarted from a checkpoint alone
// continues from the same state, equal to an uninterrupted one to the integrator's error; a
// co-simulation state appends the step's memory (write_step_memory) and continues bit for bit.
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

/// The SPH step's memory (sph::StepMemory) as a block of its own, appended to a checkpoint by a
/// co-simulation state so that a restore continues bit for bit (the settled-state cache has no
/// need of it: a run starts with fresh rates).
void write_step_memory(std::ostream& out, const sph::StepMemory& memory);
/// Read a block for `particles` particles (or an empty one, saved before the first step).
/// Throws IoError naming `label`.
sph::StepMemory read_step_memory(std::istream& in, const std::string& label,
                                 std::uint64_t particles);

/// True when the stream starts with the liquid checkpoint's magic (the stream is rewound).
bool is_liquid_checkpoint(std::istream& in);

}  // namespace cargodyn::io
