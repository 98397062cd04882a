// The vehicle side of a scenario: the vehicle TOML file (masses, geometry, suspension, tyres) and
// the scenario's [vehicle], [manoeuvre] and [driver] tables, validated key by key (file:line,
// key, expected, found) with the shared TableReader.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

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
    vehicle::TruckParameters truck;
    std::optional<std::filesystem::path> mjcf;   ///< user-edited MJCF replacing the generated one
    vehicle::ManoeuvreConfig manoeuvre;
    vehicle::DriverParameters driver;
    bool figures = true;                         ///< [output] figures
    int csv_precision = 8;                       ///< [output] csv_precision
};

/// True when the scenario file has both [vehicle] and [manoeuvre] tables.
bool is_vehicle_scenario(const std::filesystem::path& scenario_file);

/// Read the [vehicle], [manoeuvre] and [driver] tables (and the vehicle file they name). Other
/// tables ([run], [output], cargo tables) are left to scenario::load; only run.name,
/// run.duration, output.figures and output.csv_precision are read here when present.
VehicleScenario load_vehicle_scenario(const std::filesystem::path& scenario_file);

}  // namespace cargodyn::scenario
