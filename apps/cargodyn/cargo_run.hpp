// The cargo-alone run: a settled cargo driven by a prescribed tank motion, written to a run
// directory (time series, summary, VTK frames, checkpoints, figures). One loop serves every cargo
// model through cargo::CargoModel: the run owns the columns and summary fields every model
// shares (time, wrench, kinetic energy, centre of gravity, tank motion, force peaks); the model
// offers its own columns, summary fields, frames and checkpoint.
#pragma once

#include "cargodyn/setup/cargo_setup.hpp"
#include "cargodyn/io/run_directory.hpp"
#include "cargodyn/io/vtk_writer.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace cargodyn::app {

struct RunReport {
    std::size_t steps = 0;
    double wall_seconds = 0.0;
    double microseconds_per_particle_step = 0.0;
};

/// Run the scenario's [motion] for [run] duration on `cargo`, writing into `dir`:
/// timeseries.csv, frames, final.ckpt and summary.json (with the settling `facts`).
RunReport run_prescribed_motion(const scenario::Scenario& s, cargo::CargoModel& cargo,
                                const cargo::SettlingFacts& facts, io::RunDirectory& dir, bool quiet);

/// Write the settled state and its description into `dir`: settled.ckpt, tank.vtp, settle.json.
void write_settled_state(const scenario::Scenario& s, const setup::SettledCargo& settled, io::RunDirectory& dir);

/// The frames of a run: SERIES/STEM_NNNNN.vtp in the run directory, each series listed in its
/// SERIES.pvd (written from the first frame on).
class RunFrames final : public cargo::FrameSink {
public:
    explicit RunFrames(io::RunDirectory& dir) : dir_(dir) {}
    std::filesystem::path next_frame(const std::string& series, const std::string& stem, double time) override;

private:
    struct Series {
        io::PvdIndex index;
        int frames = 0;
    };
    io::RunDirectory& dir_;
    std::map<std::string, Series> series_;
};

/// Frames at a fixed rate of the cargo's clock: one at the first call, then one whenever the
/// cargo has reached the next multiple of the frame interval (none when the rate is 0).
class FrameClock {
public:
    FrameClock(io::RunDirectory& dir, double frames_per_second)
        : frames_(dir), every_(frames_per_second > 0 ? 1.0 / frames_per_second : 0.0) {}
    void maybe_write(const cargo::CargoModel& cargo);

private:
    RunFrames frames_;
    double every_;
    int count_ = 0;
};

/// Draw the figures of a finished run directory with tools/plot_cargo.py; false if it failed.
bool draw_figures(const std::filesystem::path& run_dir, bool quiet);

/// Keep the folder of a run that failed as `<target>.failed` with error.txt in it, so the last
/// checkpoint stays available; returns that path.
std::filesystem::path keep_failed_run(io::RunDirectory& dir, const std::string& error);

}  // namespace cargodyn::app
