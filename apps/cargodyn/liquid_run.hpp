// The liquid counterparts of cargo_run's functions: a settled SPH cargo driven by a prescribed
// tank motion, written to a run directory (time series, summary, particle frames with density and
// pressure, checkpoints), and the settled state with its description.
#pragma once

#include "cargo_run.hpp"
#include "cargo_setup.hpp"
#include "cargodyn/io/vtk_writer.hpp"

namespace cargodyn::app {

/// Write `settled.liquid` into `dir`: settled.ckpt (liquid checkpoint), tank.vtp, settle.json.
void write_settled_liquid(const scenario::Scenario& s, const SettledCargo& settled,
                          io::RunDirectory& dir);

/// Run the scenario's [motion] for [run] duration on `settled.liquid`, writing into `dir`: the
/// shared loop of cargo_run with the liquid's columns (density deviation, time step), summary
/// fields and frames.
RunReport run_liquid_prescribed_motion(const scenario::Scenario& s, SettledCargo& settled,
                                       io::RunDirectory& dir, bool quiet);

/// Output frames of a liquid: the particles (radius, velocity, density, pressure) as
/// `particles/frame_NNNNN.vtp` listed in particles.pvd, and the free surface (OpenVDB level set,
/// sph/free_surface.hpp) as `surface/surface_NNNNN.vtp` listed in surface.pvd, both in the tank
/// frame. Without OpenVDB in the build only the particles are written.
class LiquidFrames {
public:
    explicit LiquidFrames(io::RunDirectory& dir);
    /// Write frame number `frames()` at the cargo's time.
    void write(const cargo::LiquidCargo& cargo);
    int frames() const { return frame_; }

private:
    io::RunDirectory& dir_;
    io::PvdIndex particles_;
    io::PvdIndex surface_;
    int frame_ = 0;
};

}  // namespace cargodyn::app
