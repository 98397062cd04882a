// A coupled run: the truck (MuJoCo) driving a settled particle cargo through the co-simulation
// coupler, or the truck carrying the cargo's equivalent rigid body (cargo model "rigid").
#pragma once

#include "cargo_setup.hpp"
#include "cargodyn/io/run_directory.hpp"

#include <filesystem>

namespace cargodyn::app {

struct CoupledReport {
    double wall_seconds = 0.0;
    double cargo_seconds = 0.0;
    double coupling_seconds = 0.0;
    std::size_t intervals = 0;
};

CoupledReport run_coupled(const scenario::Scenario& s, io::RunDirectory& dir, bool quiet);

}  // namespace cargodyn::app
