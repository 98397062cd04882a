// The vehicle side of a scenario: the vehicle TOML file (masses, geometry, suspension, tyres) and
// the scenario's [vehicle], [manoeuvre] and [driver] tables, validated key by key (file:line,
// key, expected, found) with the shared TableReader.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "cargodyn/scenario/output_config.hpp"
#include "cargodyn/vehicle/manoeuvre.hpp"
#include "cargodyn/vehicle/pid_driver.hpp"
#include "cargodyn/vehicle/truck_parameters.hpp"

namespace cargodyn::scenario {

/// Read a vehicle TOML file (models/truck_18t.toml is the reference for its keys).
vehicle::TruckParameters load_truck_parameters(const std::filesystem::path& file);

/// Everything a vehicle run needs, from one scenario file.
struct VehicleScenario {
    std::filesystem::path file;                  ///< the scenario file
    std::string name = "run";                    ///< [run] name
    std::filesystem::path vehicle_file;          ///< [vehicle] file, the truck's parameters
    vehicle::TruckParameters truck;
    std::optional<std::filesystem::path> mjcf;   ///< user-edited MJCF replacing the generated one
    vehicle::ManoeuvreConfig manoeuvre;
    vehicle::DriverParameters driver;
    bool figures = true;                         ///< [output] figures
    int csv_precision = 10;                      ///< [output] csv_precision
};

/// True when the scenario file has both [vehicle] and [manoeuvre] tables.
bool is_vehicle_scenario(const std::filesystem::path& scenario_file);

/// Read the [vehicle], [manoeuvre] and [driver] tables of the parsed scenario `root` of `file`
/// (and the vehicle file they name); run.name and run.duration are read here when present, the
/// figures, CSV precision and sample rate come from `output` ([output], read once for every run).
/// scenario::load_scenario calls this; the other tables are its own.
VehicleScenario read_vehicle_scenario(const toml::table& root, const std::filesystem::path& file,
                                      const OutputConfig& output);

/// Parse `scenario_file` and read its vehicle side and [output] (the truck-alone tools and
/// tests, which build without the cargo side).
VehicleScenario load_vehicle_scenario(const std::filesystem::path& scenario_file);

}  // namespace cargodyn::scenario
