// The cargo-alone run: a settled cargo driven by a prescribed tank motion, written to a run
// directory (time series, summary, VTK frames, checkpoints, figures).
#pragma once

#include "cargo_setup.hpp"
#include "cargodyn/io/run_directory.hpp"

namespace cargodyn::app {

struct RunReport {
    std::size_t steps = 0;
    double wall_seconds = 0.0;
    double microseconds_per_particle_step = 0.0;
};

/// Run the scenario's [motion] for [run] duration on `settled`, writing into `dir`.
RunReport run_prescribed_motion(const scenario::Scenario& s, SettledCargo& settled,
                                io::RunDirectory& dir, bool quiet);

/// Write the settled state and its description (settle.json) into `dir`.
void write_settled_state(const scenario::Scenario& s, const SettledCargo& settled,
                         io::RunDirectory& dir);

/// Draw the figures of a finished run directory with tools/plot_cargo.py; false if it failed.
bool draw_figures(const std::filesystem::path& run_dir, bool quiet);

/// Keep the folder of a run that failed as `<target>.failed` with error.txt in it, so the last
/// checkpoint stays available; returns that path.
std::filesystem::path keep_failed_run(io::RunDirectory& dir, const std::string& error);

}  // namespace cargodyn::app
