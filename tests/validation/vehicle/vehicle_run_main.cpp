// Test driver: run one vehicle scenario into a directory (until `cargodyn run` wires it in).
// Usage: cargodyn_vehicle_run SCENARIO.toml RUN_DIR
//        cargodyn_vehicle_run --write-mjcf VEHICLE.toml OUT.xml   (regenerate models/*.xml)

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "cargodyn/core/error.hpp"
#include "cargodyn/scenario/vehicle_run.hpp"
#include "cargodyn/vehicle/truck_mjcf.hpp"

int main(int argc, char** argv) {
    try {
        if (argc == 4 && std::string(argv[1]) == "--write-mjcf") {
            std::ofstream out(argv[3]);
            out << cargodyn::vehicle::make_truck_mjcf(cargodyn::scenario::load_truck_parameters(argv[2]));
            return out ? 0 : 3;
        }
        if (argc != 3) {
            std::cerr << "usage: cargodyn_vehicle_run SCENARIO.toml RUN_DIR\n"
                         "       cargodyn_vehicle_run --write-mjcf VEHICLE.toml OUT.xml\n";
            return 64;
        }
        std::filesystem::create_directories(argv[2]);
        return cargodyn::scenario::run_vehicle_scenario(argv[1], argv[2], false);
    } catch (const cargodyn::Error& e) {
        std::cerr << "error: " << e.what() << "\n";
        return e.exit_code();
    }
}
