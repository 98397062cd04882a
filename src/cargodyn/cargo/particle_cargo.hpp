// A granular cargo: particles in a tank, advanced by the DEM step under a tank motion, reporting
// the wrench it puts on the tank. The unit the co-simulation will drive (architecture.md).
#pragma once

#include "cargodyn/core/rigid_motion.hpp"
#include "cargodyn/dem/dem_step.hpp"
#include "cargodyn/dem/reference_step.hpp"
#include "cargodyn/geometry/triangle_mesh.hpp"
#include "cargodyn/particles/particle_set.hpp"

#include <functional>
#include <memory>
#include <optional>

namespace cargodyn::cargo {

using MotionFunction = std::function<TankMotion(double)>;

class ParticleCargo {
public:
    /// `tank` is in the tank frame, whose origin is the wrench reference point; `dt` [s].
    ParticleCargo(geometry::TriangleMesh tank, particles::ParticleSet set, dem::DemConfig config,
                  double dt, Vec3 gravity_world = Vec3(0.0, 0.0, -standard_gravity));

    /// Advance from time() to t_end [s] under `motion`, landing on t_end exactly (the last steps
    /// of the span share it equally). Returns the wall wrench averaged over the span [N, N m,
    /// tank frame, about the tank-frame origin]. `damping_rate` [1/s] is for settling.
    /// `mean_world`, if given, receives the same mean with each step's wrench turned into world
    /// coordinates by that step's tank orientation.
    Wrench advance(double t_end, const MotionFunction& motion, double damping_rate = 0.0,
                   Wrench* mean_world = nullptr);

    double time() const { return time_; }
    void set_time(double t) { time_ = t; }
    double time_step() const { return dt_; }
    std::size_t steps_taken() const { return steps_; }
    /// Wall wrench at the end of the last step [tank frame].
    const Wrench& wrench() const { return dem_.wall_wrench(); }
    const particles::ParticleSet& particles() const { return set_; }
    particles::ParticleSet& particles() { return set_; }
    const dem::DemStep& dem() const { return dem_; }
    dem::DemStep& dem() { return dem_; }
    const geometry::TriangleMesh& tank() const { return tank_; }
    const Vec3& gravity_world() const { return gravity_world_; }

    /// Step with the reference implementation from now on (dem::ReferenceStep: stage by stage,
    /// optionally the scalar pair loop): the oracle of the bit-for-bit tests and the stage
    /// profile of the benchmark. The results are the same bits.
    void use_reference_step(dem::ReferencePairs pairs) { reference_ = dem::ReferenceStep(pairs); }

    /// Continue from a checkpoint: the particle set already holds the saved state (forces
    /// included); this restores the clock and the contact history (see dem::DemStep::restore).
    void restore(double time, std::span<const Vec3> positions_at_build,
                 const std::vector<dem::PairHistoryEntry>& history);

private:
    geometry::TriangleMesh tank_;
    particles::ParticleSet set_;
    dem::DemStep dem_;
    double dt_;
    Vec3 gravity_world_;
    double time_ = 0.0;
    std::size_t steps_ = 0;
    bool primed_ = false;
    std::optional<dem::ReferenceStep> reference_;  ///< set: step with it instead of dem_.step
};

struct SettlingParams {
    double damping_rate = 20.0;          ///< boosted global damping [1/s]
    /// Stop when |dE_kin/dt| / (m g H) stayed below this over the whole window, and the kinetic
    /// energy itself is below threshold * window * m g H [1/s].
    double energy_rate_threshold = 1e-3;
    double min_time = 0.2;               ///< [s]
    double max_time = 5.0;               ///< [s]
    double sample_interval = 0.01;       ///< energy sampling [s]
    /// The rate must stay low this long [s]: a single sample passes at every maximum of the
    /// kinetic energy, when the bed is still moving.
    double window = 0.1;
    /// A liquid's centre of gravity must have moved less than this times the tank's height over
    /// the last second [1/s] (liquid settle() only).
    double drift_threshold = 1e-4;
};

struct SettlingResult {
    double time = 0.0;             ///< settling time used [s]
    bool converged = false;        ///< criterion met before max_time
    double kinetic_energy = 0.0;   ///< at the end [J]
    double energy_rate = 0.0;      ///< normalised |dE/dt| at the end [1/s]
    double drift = 0.0;            ///< a liquid's: its centre's move over the last second / H [1/s]
};

/// Settle at rest under gravity with boosted damping until the kinetic energy stops changing,
/// then restore the physical parameters (damping off) and reset the clock to zero.
/// `on_sample(t)` is called at each energy sample (progress).
SettlingResult settle(ParticleCargo& cargo, const SettlingParams& params,
                      const std::function<void(double)>& on_sample = {});

}  // namespace cargodyn::cargo
