// One vehicle scenario end to end: load, run the manoeuvre with the truck alone (rigid cargo),
// write timeseries.csv, summary.json and figures/*.png into a given run directory.
// Called by `cargodyn run` for scenarios with [vehicle] and [manoeuvre] tables.
#pragma once

#include <filesystem>

#include "cargodyn/scenario/vehicle_tables.hpp"

namespace cargodyn::scenario {

/// Run a loaded vehicle scenario and write its results into run_dir (which must exist; the
/// caller creates it under a temporary name and renames it). Returns 0; throws cargodyn::Error
/// (ScenarioError, IoError, SimulationError) on failure. A missing Python/matplotlib only skips
/// the figures, with a note on stderr unless quiet.
/// `provenance`, if given, is a JSON object written into summary.json as "provenance".
int run_vehicle_scenario(const VehicleScenario& scenario, const std::filesystem::path& run_dir,
                         bool quiet, const std::string& provenance = {});

/// load_vehicle_scenario(scenario_file), then the above.
int run_vehicle_scenario(const std::filesystem::path& scenario_file,
                         const std::filesystem::path& run_dir, bool quiet);

/// Write the time series with units in the header (one row per sample).
void write_vehicle_timeseries(const vehicle::ManoeuvreResult& result,
                              const std::filesystem::path& file, int precision);

/// Write the manoeuvre's figures of merit as JSON; `provenance`, if given, is a JSON object
/// (what made the result) written last, as "provenance".
void write_vehicle_summary(const VehicleScenario& scenario, const vehicle::ManoeuvreResult& result,
                           const std::filesystem::path& file, const std::string& provenance = {});

/// Run tools/plot_vehicle.py on a run directory (figures/*.png); false if it failed.
bool plot_vehicle_figures(const std::filesystem::path& run_dir, bool quiet);

}  // namespace cargodyn::scenario
