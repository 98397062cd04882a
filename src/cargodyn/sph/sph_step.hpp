// One weakly compressible SPH time step of a liquid in the tank frame: continuity density, Tait
// pressure, momentum with Monaghan artificial viscosity and optional laminar viscosity, delta-SPH
// density diffusion, penalty walls on the tank mesh, gravity and the inertial forces of the moving
// frame, advanced with step-size control by a kick-drift-kick Verlet step (one rate evaluation) or
// Monaghan's predictor-corrector leapfrog (two).
// References: Monaghan 1994 (J. Comput. Phys. 110:399), Monaghan 1992 (ARA&A 30:543), Molteni &
// Colagrossi 2009 (CPC 180:861) with the hydrostatic correction of Fourtakas et al. 2019
// (Comput. Fluids 190:346), Morris et al. 1997 (J. Comput. Phys. 136:214), Monaghan & Kos 1999
// (J. Waterway 125:145) for the step control, Verlet 1967 and Swope et al. 1982 (J. Chem. Phys.
// 76:637) for the velocity Verlet step. Formulas and numbering: docs/models/sph.md.
//
// Design note: the rates of a particle are summed over its full neighbour row (the half list
// and its transpose, NeighborGrid), each pair evaluated from both sides. The two sides are
// antisymmetric to the last bit, so momentum is conserved as with one evaluation per pair, and
// the per-pair storage and gather of a half-list scatter are gone: at 80 pairs a particle they
// were 40 bytes a pair written and read twice, far beyond the cache (docs/benchmarks.md, "SPH").
// A run is bit-for-bit the same for any thread count (all reductions are min/max or fixed-order
// sums). The Verlet step evaluates the rates once, at the end position with the predicted velocity
// and density; the predictor-corrector twice, at the midpoint and at the end state. Either way
// the last evaluation gives the next step size and the next step's start rates. The particle set
// is re-sorted by cell only where the start rates (Verlet: at the step start) or nothing
// (predictor-corrector: at the step end) refers to old indices; a rebuild elsewhere in the step
// is made in place. Boundary particles have their own list (BoundaryNeighbors), rebuilt with the fluid's,
// whose pairs belong to the fluid particle alone.
#pragma once

#include "cargodyn/core/rigid_motion.hpp"
#include "cargodyn/geometry/mesh_contact_grid.hpp"
#include "cargodyn/geometry/triangle_mesh.hpp"
#include "cargodyn/particles/neighbor_grid.hpp"
#include "cargodyn/particles/particle_set.hpp"
#include "cargodyn/sph/boundary_neighbors.hpp"
#include "cargodyn/sph/boundary_particles.hpp"
#include "cargodyn/sph/fluid_state.hpp"
#include "cargodyn/sph/kernel.hpp"
#include "cargodyn/sph/penalty_wall.hpp"
#include "cargodyn/sph/wall_method.hpp"
#include "cargodyn/sph/tait_equation.hpp"

#include <array>
#include <string_view>
#include <span>
#include <string>
#include <vector>

namespace cargodyn::sph {

/// The stages of a rate evaluation and a step, for the timers.
enum class Stage { update_neighbors, pair_rates, wall_forces, body_forces, integrate, check, count };
const char* stage_name(Stage stage);

/// Parameters of the liquid model (scenario table [cargo.liquid]; docs/models/sph.md, table 1).
struct SphConfig {
    double spacing = 0.01;          ///< initial particle spacing dx [m]
    double density = 1000.0;        ///< reference density rho0 [kg/m^3]
    double speed_of_sound = 20.0;   ///< c0, at least 10x the largest flow speed [m/s]
    double gamma = 7.0;             ///< Tait exponent [-]
    double smoothing_ratio = 1.5;   ///< h / dx; 1.5 keeps lattice moments within 1e-3 [-]
    std::string kernel = std::string(WendlandC2::keyword);  ///< a keyword of kernel_keywords()
    double artificial_viscosity = 0.01;  ///< Monaghan alpha [-] (sph.md, "Dissipation")
    double kinematic_viscosity = 0.0;    ///< laminar nu (Morris 1997), 0 = off [m^2/s]
    double density_diffusion = 0.02;     ///< delta-SPH coefficient delta, 0 = off [-] (likewise)
    double courant = 0.3;                ///< C in dt = C min(dt_f, dt_cv, dt_nu) [-]; Monaghan 1994
    /// Time integrator, a keyword of integrator_keywords(): "verlet" (kick-drift-kick, one rate
    /// evaluation per step, the default) or "predictor_corrector" (Monaghan's, two; sph.md,
    /// "Time stepping").
    std::string integrator = "verlet";
    /// Wall method, a keyword of wall_method_keywords(): "boundary_particles" (Adami et al.
    /// 2012, the default chosen by validation, sph.md, "Walls") or "penalty" (particle-mesh
    /// penalty force, as for DEM).
    std::string wall = std::string(BoundaryParticles::keyword);
    WallMethods::ParameterSet wall_parameters;  ///< each method's own (the run's reads its own)
    /// The penalty's parameters: the penalty method's, and the backstop's behind boundary particles.
    const PenaltyWall::Parameters& penalty() const {
        return std::get<PenaltyWall::Parameters>(wall_parameters);
    }
    double skin_fraction = 0.1;          ///< Verlet skin / kernel support [-]
    double max_density_deviation = 0.3;  ///< stop when |rho / rho0 - 1| exceeds this [-]
    double domain_margin = 0.0;          ///< neighbour grid beyond the mesh bounds [m]; 0 = support

    /// Smoothing length h = smoothing_ratio dx [m].
    double smoothing_length() const { return smoothing_ratio * spacing; }
    /// Particle mass rho0 dx^3 [kg].
    double particle_mass() const { return density * spacing * spacing * spacing; }
    /// Throws SimulationError naming the first value out of range.
    void validate() const;
};

/// The time integrators (SphConfig::integrator).
std::vector<std::string_view> integrator_keywords();

/// What a step carries over from the last one besides the particle state: the rates of the last
/// evaluation, its wall wrench, the step size it allows and the positions the neighbour lists
/// were built at (which decide when they are rebuilt and the particles re-sorted, and with that
/// the order of every sum). A state restored with it continues bit for bit with either
/// integrator; without it, prime() recomputes the rates at the state (the Verlet step's last
/// evaluation is at the predicted state, not the state itself) and re-sorts the particles.
struct StepMemory {
    std::vector<Vec3> acceleration;   ///< [m/s^2, tank frame]
    std::vector<double> density_rate; ///< [kg/m^3/s]
    Wrench wall_wrench;               ///< [N, N m, tank frame]
    double stable_time_step = 0.0;    ///< [s]
    std::vector<Vec3> built_positions;  ///< the fluid's positions at the last list build [m]
};

class SphStep {
public:
    /// `mesh` is the tank in the tank frame (its origin is the wrench reference point).
    SphStep(const SphConfig& config, const geometry::TriangleMesh& mesh);

    /// Compute the rates of the current state so the first step starts from them. Sets every
    /// particle's radius to half the kernel support (the neighbour range, not a size).
    void prime(particles::ParticleSet& set, FluidState& fluid, const FrameLoads& loads,
               double damping_rate = 0.0);
    /// Advance by dt [s] (at most stable_time_step()). `mid` and `end` hold the frame motion at
    /// the midpoint and the end of the step; `damping_rate` [1/s] adds global velocity damping
    /// (settling only). May re-sort the particles by cell at the end of the step.
    void step(particles::ParticleSet& set, FluidState& fluid, const FrameLoads& mid,
              const FrameLoads& end, double dt, double damping_rate = 0.0);

    /// The rates of the last evaluation and what goes with them, and their restoration in place of
    /// prime() (the set and fluid must be the state they were saved with).
    StepMemory memory() const;
    void resume(particles::ParticleSet& set, const FluidState& fluid, StepMemory memory);

    /// Step size allowed by the state of the last evaluation: C min(dt_f, dt_cv, dt_nu) and a
    /// twentieth of the penalty wall contact period (a tenth for the backstop behind boundary
    /// particles) [s] (sph.md, eq. 12).
    double stable_time_step() const { return stable_dt_; }
    /// Wall wrench of the midpoint evaluation of the last step: the one whose impulse moved the
    /// fluid, so its dt-weighted sum is exactly the impulse on the walls [N, N m, tank frame,
    /// about the tank-frame origin]. Force of the liquid on the tank.
    const Wrench& step_wall_wrench() const { return step_wrench_; }
    /// Wall wrench at the last evaluation (the current state) [N, N m, tank frame].
    const Wrench& wall_wrench() const { return wrench_; }

    /// Acceleration [m/s^2, tank frame] and density rate [kg/m^3/s] at the current state.
    std::span<const Vec3> acceleration() const { return acc_; }
    std::span<const double> density_rate() const { return drho_; }
    /// Number of fluid particles with a penalty contact at the last evaluation.
    std::size_t wall_contact_count() const { return wall_contacts_; }
    /// Boundary particles (empty for the penalty wall method).
    const BoundaryParticles& boundary() const { return boundary_; }
    /// Extrapolated pressure of each boundary particle at the last evaluation [Pa].
    std::span<const double> boundary_pressure() const { return boundary_p_; }
    bool uses_boundary_particles() const { return particles_wall_; }

    const SphConfig& config() const { return config_; }
    const Kernel& kernel() const { return kernel_; }
    const TaitEquation& equation_of_state() const { return eos_; }
    const PenaltyWall& wall() const { return wall_; }
    const particles::NeighborGrid& neighbors() const { return grid_; }
    std::size_t evaluations() const { return evaluations_; }
    /// Seconds spent in each stage since construction.
    const std::array<double, static_cast<int>(Stage::count)>& stage_seconds() const {
        return stage_seconds_;
    }

private:
    void step_predictor_corrector(particles::ParticleSet& set, FluidState& fluid,
                                  const FrameLoads& mid, const FrameLoads& end, double dt,
                                  double damping_rate);
    void step_verlet(particles::ParticleSet& set, FluidState& fluid, const FrameLoads& end,
                     double dt, double damping_rate);
    void evaluate(particles::ParticleSet& set, FluidState& fluid, const FrameLoads& loads,
                  double damping_rate, bool may_sort);
    void update_neighbors(particles::ParticleSet& set, FluidState& fluid, bool may_sort);
    template <class K>
    void pair_rates(const particles::ParticleSet& set, const FluidState& fluid, const K& kernel,
                    const Vec3& g_eff);
    template <class K>
    void boundary_pressure(const particles::ParticleSet& set, const FluidState& fluid,
                           const K& kernel, const FrameLoads& loads);
    template <class K>
    void boundary_rates(const particles::ParticleSet& set, const FluidState& fluid,
                        const K& kernel);
    void wall_forces(const particles::ParticleSet& set);
    void body_forces(const particles::ParticleSet& set, const FrameLoads& loads,
                     double damping_rate);
    void check(const particles::ParticleSet& set, const FluidState& fluid, Stage after) const;

    SphConfig config_;
    Kernel kernel_;
    TaitEquation eos_;
    PenaltyWall wall_;
    bool particles_wall_;
    bool verlet_;
    geometry::MeshContactGrid walls_;
    BoundaryParticles boundary_;
    particles::NeighborGrid grid_;
    BoundaryNeighbors boundary_list_;
    std::vector<double> boundary_p_;    ///< extrapolated boundary pressure [Pa]
    std::vector<double> boundary_rho_;  ///< its density by the Tait equation [kg/m^3]

    // per particle
    std::vector<double> pressure_;       ///< [Pa]
    std::vector<double> pressure_term_;  ///< p / rho^2 [Pa m^6/kg^2]
    std::vector<double> volume_;         ///< m / rho [m^3]
    std::vector<Vec3> acc_;              ///< [m/s^2]
    std::vector<double> drho_;           ///< [kg/m^3/s]
    std::vector<Vec3> wall_force_;       ///< force of the particle on the walls [N]
    std::vector<Vec3> wall_moment_;      ///< its moment about the tank-frame origin [N m]
    std::vector<Vec3> x0_, v0_;          ///< predictor-corrector: the start state; Verlet: v0_
    std::vector<double> rho0_;           ///< and rho0_ hold the half-step velocity and density

    Wrench wrench_, step_wrench_;
    double stable_dt_ = 0.0;
    double max_mu_ = 0.0;                ///< largest |h v_ij . r_ij / (r^2 + 0.01 h^2)| [m/s]
    std::size_t wall_contacts_ = 0;
    std::size_t evaluations_ = 0;
    std::array<double, static_cast<int>(Stage::count)> stage_seconds_{};
};

/// Kinetic energy relative to the tank plus the Tait internal energy
/// sum m_i B / rho0 [ (rho/rho0)^(gamma-1) / (gamma-1) + rho0/rho - gamma/(gamma-1) ] [J]
/// (zero at rho = rho0; sph.md, eq. 14).
double fluid_energy(const particles::ParticleSet& set, const FluidState& fluid,
                    const TaitEquation& eos);

}  // namespace cargodyn::sph
