// From scenario structs to the objects the cargo side runs with: tank mesh, DEM configuration,
// fill, time step, prescribed motion. The glue between scenario/ and cargo/.
#pragma once

#include "cargodyn/cargo/lattice_fill.hpp"
#include "cargodyn/cargo/liquid_cargo.hpp"
#include "cargodyn/cargo/particle_cargo.hpp"
#include "cargodyn/cargo/prescribed_motion.hpp"
#include "cargodyn/scenario/scenario.hpp"

#include <memory>
#include <string>

namespace cargodyn::app {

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

/// A settled cargo: from the scenario's checkpoint, or filled and settled now. Exactly one of
/// `cargo` (granular, rigid) and `liquid` (model = "liquid") is set.
struct SettledCargo {
    std::unique_ptr<cargo::ParticleCargo> cargo;
    std::unique_ptr<cargo::LiquidCargo> liquid;
    cargo::SettlingResult settling;  ///< time 0 and converged when loaded from a checkpoint
    bool from_checkpoint = false;  ///< loaded, from the scenario's checkpoint or the cache
    bool from_cache = false;       ///< loaded from the settled-state cache
};

/// The particle set of whichever cargo it holds.
const particles::ParticleSet& settled_particles(const SettledCargo& settled);

/// Where the settled state of a scenario is cached: $CARGODYN_CACHE_DIR, else
/// $XDG_CACHE_HOME/cargodyn, else ~/.cache/cargodyn; the file is named by the fingerprint.
std::filesystem::path settled_cache_file(const scenario::Scenario& s);
/// The scenario's checkpoint, else a cached settled state of the same fingerprint, else fill and
/// settle now (and cache the result).
SettledCargo make_settled_cargo(const scenario::Scenario& s, bool quiet);

}  // namespace cargodyn::app
