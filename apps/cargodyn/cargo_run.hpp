// The cargo-alone run: a settled cargo driven by a prescribed tank motion, written to a run
// directory (time series, summary, VTK frames, checkpoints, figures). One loop serves every cargo
// model; a model adds its own columns, summary fields, frames and checkpoint through
// PrescribedMotionCargo (the granular one here, the liquid one in liquid_run.cpp).
#pragma once

#include "cargo_setup.hpp"
#include "cargodyn/io/csv_writer.hpp"
#include "cargodyn/io/json_writer.hpp"
#include "cargodyn/io/run_directory.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cargodyn::app {

struct RunReport {
    std::size_t steps = 0;
    double wall_seconds = 0.0;
    double microseconds_per_particle_step = 0.0;
};

/// The mean wall wrench of the cargo over one sample span, in both frames [N, N m, about the
/// tank-frame origin].
struct SampleWrench {
    Wrench tank;
    Wrench world;
};

/// A cargo model as the prescribed-motion run sees it. The run owns the loop, the columns and
/// summary fields every model shares (time, wrench, kinetic energy, centre of mass, tank motion,
/// force peaks); the model adds its own. Called once per sample, never per particle.
class PrescribedMotionCargo {
public:
    virtual ~PrescribedMotionCargo() = default;

    virtual const particles::ParticleSet& particles() const = 0;
    virtual std::size_t steps_taken() const = 0;
    /// Shown by the progress bar ("running 3500 particles").
    virtual std::string progress_label() const = 0;
    /// The model's columns, written between the centre of mass and the tank position.
    virtual std::vector<io::CsvColumn> model_columns() const = 0;

    /// Advance to time `t` [s] under `motion`.
    virtual SampleWrench advance(double t, const cargo::MotionFunction& motion) = 0;
    /// Append the values of model_columns() at the current state to `row`, and track their peaks
    /// for add_summary_tail().
    virtual void record_sample(std::vector<double>& row) = 0;
    /// Write one output frame (particles, and whatever else the model draws) at the cargo's time.
    virtual void write_frame() = 0;
    /// Write the current state as a checkpoint the model can restart from.
    virtual void write_checkpoint(const std::filesystem::path& file,
                                  const std::string& fingerprint) const = 0;

    /// summary.json fields after the name: what the cargo is, its mass and its time step.
    virtual void add_summary_head(io::JsonValue& summary, const RunReport& report,
                                  double duration) const = 0;
    /// summary.json fields after the cargo weight: the model's peaks and its stage shares.
    virtual void add_summary_tail(io::JsonValue& summary) const = 0;
};

/// Run the scenario's [motion] for [run] duration on `settled`, writing into `dir`.
RunReport run_prescribed_motion(const scenario::Scenario& s, SettledCargo& settled,
                                io::RunDirectory& dir, bool quiet);

/// The loop of run_prescribed_motion for any cargo model: timeseries.csv, frames, final.ckpt
/// and summary.json (with the settling facts of `settled`).
RunReport run_prescribed_motion(const scenario::Scenario& s, const SettledCargo& settled,
                                PrescribedMotionCargo& cargo, io::RunDirectory& dir, bool quiet);

/// Each stage's share of the time a step has spent, by stage name [-]; `Step` is dem::DemStep or
/// sph::SphStep, `Stage` its stage enum.
template <class Stage, class Step>
io::JsonValue stage_shares(const Step& step) {
    io::JsonValue shares = io::JsonValue::object();
    double total = 0.0;
    for (double seconds : step.stage_seconds()) total += seconds;
    for (int k = 0; k < static_cast<int>(Stage::count); ++k)
        shares[stage_name(static_cast<Stage>(k))] =
            total > 0 ? step.stage_seconds()[k] / total : 0.0;
    return shares;
}

/// Write the settled state and its description (settle.json) into `dir`.
void write_settled_state(const scenario::Scenario& s, const SettledCargo& settled,
                         io::RunDirectory& dir);

/// Draw the figures of a finished run directory with tools/plot_cargo.py; false if it failed.
bool draw_figures(const std::filesystem::path& run_dir, bool quiet);

/// Keep the folder of a run that failed as `<target>.failed` with error.txt in it, so the last
/// checkpoint stays available; returns that path.
std::filesystem::path keep_failed_run(io::RunDirectory& dir, const std::string& error);

}  // namespace cargodyn::app
