// Test driver: run one vehicle scenario into a directory (until `cargodyn run` wires it in).
// Usage: cargodyn_vehicle_run SCENARIO.toml RUN_DIR

#include <filesystem>
#include <iostream>

#include "cargodyn/core/error.hpp"
#include "cargodyn/scenario/vehicle_run.hpp"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: cargodyn_vehicle_run SCENARIO.toml RUN_DIR\n";
        return 64;
    }
    try {
        std::filesystem::create_directories(argv[2]);
        return cargodyn::scenario::run_vehicle_scenario(argv[1], argv[2], false);
    } catch (const cargodyn::Error& e) {
        std::cerr << "error: " << e.what() << "\n";
        return e.exit_code();
    }
}
