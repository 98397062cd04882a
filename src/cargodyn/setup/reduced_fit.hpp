// cargodyn fit-reduced: the parameters of a reduced cargo model identified from particle runs
// (docs/models/reduced_cargo.md). Liquid: the runs accelerate the tank along x or y
// (scenarios/fit/), and the sloshing part of the wall force and moment (the measured ones less
// the rigid twin's) gives each direction's modes by variable projection (cargo/modal_fit.hpp).
// Granular: the reduced bed itself is run under each run's motion and its parameters are those
// whose wrench comes closest to the particles' (Nelder-Mead on the normalised residual).
#pragma once

#include "cargodyn/cargo/reduced_parameters.hpp"
#include "cargodyn/scenario/scenario.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace cargodyn::setup {

/// One direction's fit against the theory's modes, for the report.
struct FittedDirection {
    std::string direction;                     ///< "along" or "across"
    std::vector<cargo::SloshMode> fitted;      ///< the whole tank's modes
    std::vector<cargo::SloshMode> theory;      ///< compartment 1's theory, scaled to the tank
    /// What the theory is where there is none: "" (theory), "extrapolated beyond the Ritz table"
    /// (a cylinder filled beyond h/D 0.2-0.8), "the box of its bounds, no theory" (an STL tank)
    std::string theory_note;
    std::string note;                          ///< why fewer modes than asked, if so
    double force_residual = 0.0;               ///< RMS(residual) / RMS(sloshing force) [-]
    double moment_residual = 0.0;              ///< the same for the moment [-]
    std::vector<std::filesystem::path> runs;   ///< the runs it came from
};

struct LiquidFit {
    std::vector<scenario::FittedCompartment> compartments;  ///< the modes shared out by mass
    std::vector<FittedDirection> directions;
    /// From the runs that turn the tank (roll_sine, a table), if any: the liquid's moments of
    /// inertia about x, y, z over the frozen liquid's that, with the fitted modes, explain their
    /// moments best [-]; 1 about an axis no run turns.
    std::array<double, 3> inertia_factors{1.0, 1.0, 1.0};
    std::vector<std::pair<std::filesystem::path, int>> inertia_runs;  ///< each with its axis
};

struct GranularFit {
    cargo::HeapParameters parameters;
    double residual_before = 0.0;  ///< the normalised residual of the defaults [-]
    double residual_after = 0.0;   ///< and of the fit [-]
    int evaluations = 0;
};

/// A finished prescribed-motion run of a particle cargo, as the fit reads it.
struct FitRun {
    std::filesystem::path dir;
    scenario::Scenario scenario;  ///< its scenario.resolved.toml
    std::vector<double> time;     ///< sample ends [s]
    std::vector<Vec3> force;      ///< the mean wall force over each sample [N, tank axes]
    std::vector<Vec3> torque;     ///< the mean wall torque [N m, tank axes, about the origin]
};

/// Read a run folder (scenario.resolved.toml, timeseries.csv). Throws IoError or ScenarioError
/// for a folder that is not a finished prescribed-motion run of a granular or liquid cargo.
FitRun read_fit_run(const std::filesystem::path& dir);

/// Fit `modes` modes per direction to liquid runs of one tank and cargo: constant_acceleration
/// runs along x or y give the modes, runs that turn the tank the inertia about their axis.
LiquidFit fit_liquid(const std::vector<FitRun>& runs, int modes);

/// Fit the reduced bed's parameters to granular runs of one tank and cargo.
GranularFit fit_granular(const std::vector<FitRun>& runs);

}  // namespace cargodyn::setup
