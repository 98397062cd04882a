// What made a result: the program's version and commit, the host and the thread count, recorded
// in every result's summary (and printed by `cargodyn --version`).
#pragma once

#include "cargodyn/io/json_writer.hpp"

#include <string>

namespace cargodyn::app {

/// The project version (CMake's) and the commit the program was built from, "-modified" when the
/// working tree had changes, "unknown" outside a git checkout (generated: cmake/write_version.cmake).
const char* version();
const char* commit();

/// "cargodyn 0.1.0 (commit 1a2b3c4d5e6f)".
std::string version_line();

/// {"version", "commit", "host", "threads"}.
io::JsonValue provenance(int threads);

/// The same as the text of a JSON object, for writers that do not use io::JsonValue.
std::string provenance_json(int threads);

}  // namespace cargodyn::app
