// From a scenario to the objects a run drives: tank mesh, DEM and SPH configuration, fill, time
// step, prescribed motion, the settled state (checkpoint, cache, or fill and settle) and the cargo
// model itself. The glue between scenario/ and cargo/, in a library so that every entry point
// (the command-line program, a co-simulation FMU, a Python module) builds a cargo the same way.
#pragma once

#include "cargodyn/cargo/cargo_model.hpp"
#include "cargodyn/cargo/lattice_fill.hpp"
#include "cargodyn/cargo/liquid_cargo.hpp"
#include "cargodyn/cargo/packing.hpp"
#include "cargodyn/cargo/particle_cargo.hpp"
#include "cargodyn/cargo/prescribed_motion.hpp"
#include "cargodyn/scenario/scenario.hpp"

#include <memory>
#include <optional>
#include <string>

namespace cargodyn::setup {

/// The tank mesh in the tank frame: the reference point (centre of gravity) is the origin.
geometry::TriangleMesh make_tank(const scenario::Scenario& s);
dem::DemConfig make_dem_config(const scenario::GranularConfig& g);
cargo::FillSpec make_fill(const scenario::Scenario& s);
/// The SPH parameters of [cargo.liquid].
sph::SphConfig make_sph_config(const scenario::LiquidConfig& l);
cargo::LiquidFillSpec make_liquid_fill(const scenario::Scenario& s);
/// The DEM step [s]: the scenario's, or derived from the stiffness and the smallest particle.
double time_step(const scenario::Scenario& s);
std::unique_ptr<cargo::PrescribedMotion> make_motion(const scenario::MotionConfig& m);
cargo::SettlingParams make_settling(const scenario::SettlingConfig& s);
/// Identifies a settled state: everything that went into filling and settling it.
std::string fingerprint(const scenario::Scenario& s);

/// Read the scenario's [cargo] checkpoint whole, as the run will (the model it settles as decides
/// granular or liquid); throws IoError for a file that is not one. Returns the differences
/// between the fingerprint it was made with and the scenario's ("" when they agree): a
/// checkpoint of another tank or cargo is loaded as it is, which check reports.
std::string check_checkpoint(const scenario::Scenario& s);

/// A settled particle cargo (granular or liquid, as the scenario's cargo settles: a rigid cargo
/// settles as the particle model its table describes), and how it came to be.
struct SettledCargo {
    std::unique_ptr<cargo::CargoModel> model;
    cargo::SettlingFacts facts;  ///< time 0 and converged when loaded from a checkpoint
};

/// Where the settled state of a scenario is cached: $CARGODYN_CACHE_DIR, else
/// $XDG_CACHE_HOME/cargodyn, else ~/.cache/cargodyn; the file is named by the fingerprint.
std::filesystem::path settled_cache_file(const scenario::Scenario& s);
/// The scenario's checkpoint, else a cached settled state of the same fingerprint, else fill and
/// settle now (and cache the result).
SettledCargo make_settled_cargo(const scenario::Scenario& s, bool quiet);

/// The packing of the settled granular bed (cargo::measure_packing) when the scenario's
/// checkpoint or the settled-state cache holds it; nothing when the cargo is not granular or is
/// not settled yet. `source` receives the file it was measured from.
std::optional<cargo::PackingMeasure> settled_packing(const scenario::Scenario& s,
                                                     std::filesystem::path* source = nullptr);

/// The scenario's cargo model from its settled state: the settled particles themselves, or for
/// model = "rigid" their rigid twin (same mass, centre of gravity and inertia), for model =
/// "reduced" their reduced model (reduced_setup.hpp). The one place
/// that asks which kind a cargo is.
std::unique_ptr<cargo::CargoModel> make_cargo_model(const scenario::Scenario& s, SettledCargo settled);

}  // namespace cargodyn::setup
