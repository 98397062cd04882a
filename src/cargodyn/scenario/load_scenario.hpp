// Reads one scenario TOML file into the plain structs of scenario.hpp, validating every key
// (type, range, keyword) and the rules between keys; errors name file, line, key, expected and
// found value (house-style B.8). The vehicle-side tables are read by the vehicle side's reader
// (vehicle_tables.hpp, coupling_config.hpp) from the same parsed file.
#pragma once

#include "cargodyn/scenario/scenario.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <vector>

namespace cargodyn::scenario {

/// Top-level tables load_scenario reads itself.
inline const std::vector<std::string> cargo_tables = {"run",      "tank",   "cargo",
                                                      "settling", "motion", "output"};

/// Top-level tables of a run with a truck, read by the vehicle side's readers (recorded in
/// Scenario::vehicle_tables).
inline const std::vector<std::string> deferred_tables = {"vehicle", "manoeuvre", "driver",
                                                         "coupling"};

/// Load and validate a scenario file, every table of it, for every kind of run. Relative paths
/// in it are resolved against the folder of `file`; referenced files (tank mesh, motion table,
/// vehicle file) must exist. Throws ScenarioError.
Scenario load_scenario(const std::filesystem::path& file);

/// The same from a parsed document (a file changed by overrides: Python's Scenario.set, a
/// study's variant); `file` names it in messages and anchors its relative paths. Nodes an
/// override set have no line: messages then say "FILE (as overridden)".
Scenario load_scenario(const toml::table& root, const std::filesystem::path& file);

}  // namespace cargodyn::scenario
