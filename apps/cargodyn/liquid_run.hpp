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

/// Run the scenario's [motion] for [run] duration on `settled.liquid`, writing into `dir`.
RunReport run_liquid_prescribed_motion(const scenario::Scenario& s, SettledCargo& settled,
                                       io::RunDirectory& dir, bool quiet);

/// One particle frame of a liquid (points with radius, velocity, density, pressure) as
/// `particles/frame_NNNNN.vtp`, added to `pvd` at the cargo's time.
void write_liquid_frame(io::RunDirectory& dir, io::PvdIndex& pvd, const cargo::LiquidCargo& cargo,
                        int index);

}  // namespace cargodyn::app
