// What made a result: the program's version and commit, the host and the thread count, the files
// the scenario named and their hashes, recorded in every result's summary (and printed by
// `cargodyn --version`); and the scenario itself as it was read (scenario.resolved.toml).
#pragma once

#include "cargodyn/io/json_writer.hpp"
#include "cargodyn/scenario/scenario.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace cargodyn::app {

/// The project version (CMake's) and the commit the program was built from, "-modified" when the
/// working tree had changes, "unknown" outside a git checkout (generated: cmake/write_version.cmake).
const char* version();
const char* commit();

/// "cargodyn 0.1.0 (commit 1a2b3c4d5e6f)".
std::string version_line();

/// FNV-1a (64 bit) of a file's bytes, the hash the settled cache uses for its key. Throws
/// IoError naming the file when it cannot be read.
std::uint64_t file_hash(const std::filesystem::path& file);

/// {"version", "commit", "host", "threads", "files"}: threads is the count the run used (the
/// scenario's after `-j` and OpenMP's default); files maps the absolute path of the scenario and
/// of each file it names (tank mesh, motion table, checkpoint, vehicle file, MJCF) to its
/// file_hash as 16 hexadecimal digits.
io::JsonValue provenance(const scenario::Scenario& s);

/// The same as the text of a JSON object on one line, for writers that do not use io::JsonValue.
std::string provenance_json(const scenario::Scenario& s);

/// Write `dir`/scenario.resolved.toml: scenario::write_scenario(s).
void write_resolved_scenario(const scenario::Scenario& s, const std::filesystem::path& dir);

}  // namespace cargodyn::app
