// A liquid cargo: SPH particles in a tank, advanced by the SPH step under a tank motion with an
// adaptive step that lands on each interval's end, reporting the wrench it puts on the tank. The
// liquid counterpart of ParticleCargo (architecture.md, "The cargo side"; docs/models/sph.md).
#pragma once

#include "cargodyn/cargo/liquid_fill.hpp"
#include "cargodyn/cargo/particle_cargo.hpp"
#include "cargodyn/core/rigid_motion.hpp"
#include "cargodyn/geometry/triangle_mesh.hpp"
#include "cargodyn/sph/sph_step.hpp"

#include <functional>

namespace cargodyn::cargo {

class LiquidCargo {
public:
    /// `tank` is in the tank frame, whose origin is the wrench reference point.
    LiquidCargo(geometry::TriangleMesh tank, LiquidFill fill, sph::SphConfig config,
                Vec3 gravity_world = Vec3(0.0, 0.0, -standard_gravity));

    /// Advance from time() to t_end [s] under `motion` with steps chosen by the SPH step control
    /// (sph.md, eq. 12), the last one shortened to land on t_end exactly (and the one before
    /// split in two halves rather than leave a sliver). Returns the wall wrench averaged over the
    /// span, sum dt_k W_k / (t_end - t0) with W_k the midpoint wrench of step k [N, N m, tank
    /// frame, about the tank-frame origin]. `damping_rate` [1/s] is for settling.
    /// `mean_world`, if given, receives the same mean with each step's wrench turned into world
    /// coordinates by the tank orientation at that step's midpoint.
    Wrench advance(double t_end, const MotionFunction& motion, double damping_rate = 0.0,
                   Wrench* mean_world = nullptr);

    /// The SPH step's memory (rates of the last evaluation), for a co-simulation state, and its
    /// restoration: the next advance() with `damping_rate` continues without a fresh prime().
    sph::StepMemory step_memory() const { return sph_.memory(); }
    void resume(sph::StepMemory memory, double damping_rate = 0.0);

    double time() const { return time_; }
    void set_time(double t) { time_ = t; }
    /// Length of the last step taken [s].
    double last_time_step() const { return last_dt_; }
    std::size_t steps_taken() const { return steps_; }
    /// Upper bound on the step [s]; 0 = none (the step control alone).
    void set_max_time_step(double dt) { max_dt_ = dt; }
    /// Wall wrench at the current state [tank frame].
    const Wrench& wrench() const { return sph_.wall_wrench(); }
    const particles::ParticleSet& particles() const { return set_; }
    particles::ParticleSet& particles() { return set_; }
    const sph::FluidState& fluid() const { return fluid_; }
    sph::FluidState& fluid() { return fluid_; }
    const sph::SphStep& sph() const { return sph_; }
    const geometry::TriangleMesh& tank() const { return tank_; }
    const Vec3& gravity_world() const { return gravity_world_; }
    /// Still free surface per compartment from the fill [m, tank frame].
    const std::vector<double>& fill_surface_height() const { return surface_height_; }

private:
    geometry::TriangleMesh tank_;
    particles::ParticleSet set_;
    sph::FluidState fluid_;
    std::vector<double> surface_height_;
    sph::SphStep sph_;
    Vec3 gravity_world_;
    double time_ = 0.0;
    double last_dt_ = 0.0;
    double max_dt_ = 0.0;
    double primed_damping_ = 0.0;
    std::size_t steps_ = 0;
    bool primed_ = false;
};

/// Settle at rest under gravity with boosted damping until the liquid is at rest, then reset the
/// clock to zero; the next advance() without damping re-evaluates the rates undamped. It stops
/// at the first energy sample after min_time (and after a second) at which the normalised rate
/// |dE_kin/dt| / (m g H) is below energy_rate_threshold and the centre of gravity has moved less
/// than drift_threshold H over the last second. The drift matters because the lattice fill leaves
/// gaps along curved walls (sites are kept dx/2 from the wall, the boundary layer lies dx/2
/// behind it): a damped liquid creeps into them so slowly that its kinetic energy stays small,
/// and released it falls into them at once (the half-full cylinder at dx = 0.1 m: 25 mm of its
/// centre of gravity and 120 J within 3 s of a 3 s settle at 20 1/s; docs/models/sph.md, "Fill
/// and settling"). (The granular settle() is stricter on the kinetic energy: the rate must stay
/// below it over a whole window and the energy itself be small, because a single sample passes at
/// every maximum of a bed's kinetic energy.)
SettlingResult settle(LiquidCargo& cargo, const SettlingParams& params,
                      const std::function<void(double)>& on_sample = {});

}  // namespace cargodyn::cargo
