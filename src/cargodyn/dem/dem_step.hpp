// One DEM time step of spheres in the tank frame: velocity Verlet (Newmark beta = 0,
// gamma = 1/2), contact forces between particles and with the tank mesh, gravity and the inertial
// forces of the moving frame (architecture.md, "Tank frame formulation").
//
// Design note: pair forces are computed once per pair of the half neighbour list (partner j > owner
// i) and each share added at once: the owner's to its own sum, the partner's to the partner's
// sum (Newton's third law). The owners are visited in descending order, so a particle's sum is its
// own row first and then its partners' shares in descending owner order: a fixed sequence,
// whichever thread adds what. A thread owns a contiguous block; a partner beyond the end of the
// block belongs to the next thread, whose sums may be in use, so that share goes to a small
// buffer added after the loop in the same sequence (replay_cross_shares()). Results are therefore
// bit-for-bit the same for any thread count and partition. This replaced a per-slot result
// buffer stored in transpose order and gathered per particle in a second pass: 48 B written per
// contact and read back once, and the largest traffic of the step (docs/benchmarks.md). The
// wall wrench is summed from per-particle contributions in index order for the same reason.
// Everything after the pair forces is per particle, so the production step runs it as
// one pass: three parallel loops, and barriers, per step instead of eight, and each particle's
// data read once while it is in cache. Wall queries use a per-particle list of the triangles
// within radius + skin, made at each neighbour-list rebuild (the wall's Verlet list). The rows of
// the half list are in gap order, so the pair loops stop at the first slot beyond the drift
// limit (scan_limit()), and the law runs over batches of touching slots in SIMD (pair_batch.hpp).
#pragma once

#include "cargodyn/core/rigid_motion.hpp"
#include "cargodyn/dem/contact_law.hpp"
#include "cargodyn/dem/pair_batch.hpp"
#include "cargodyn/dem/work_partition.hpp"
#include "cargodyn/geometry/mesh_contact_grid.hpp"
#include "cargodyn/geometry/triangle_mesh.hpp"
#include "cargodyn/particles/neighbor_grid.hpp"
#include "cargodyn/particles/particle_set.hpp"

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace cargodyn::dem {

/// The stages of a step, in the order step() runs them.
enum class Stage {
    integrate_first_half,
    update_neighbors,
    pair_forces,
    wall_forces,
    body_forces,
    integrate_second_half,
    check,
    /// The production step's per-particle pass: walls, body forces, second half-kick and check
    /// in one loop (the reference step, reference_step.hpp, runs them as the stages above).
    per_particle_pass,
    count
};
const char* stage_name(Stage stage);

struct DemConfig {
    std::vector<Material> materials{Material{}};
    std::string law = HertzMindlin::keyword;  ///< a keyword of contact_law_keywords()
    double skin = 0.0;                        ///< Verlet skin [m]; 0 = 0.4 x largest radius
    double max_overlap_fraction = 0.5;        ///< stop when an overlap exceeds this x radius [-]
    double domain_margin = 0.0;               ///< grid box beyond the mesh bounds [m]; 0 = 2 radii
};

/// Tangential-spring history of one particle pair, by particle id (for checkpoints).
struct PairHistoryEntry {
    std::uint32_t owner_id = 0;
    std::uint32_t partner_id = 0;
    Vec3 spring = Vec3::Zero();  ///< from the owner's side [m, tank frame]
};

class DemStep {
  public:
    /// `mesh` is the tank in the tank frame (its origin is the wrench reference point).
    DemStep(const DemConfig& config, const geometry::TriangleMesh& mesh,
            const particles::ParticleSet& particles);

    /// Compute the forces of the current state so the first step starts from them.
    void prime(particles::ParticleSet& set, const FrameLoads& loads, double damping_rate = 0.0);
    /// Advance by dt [s]. `loads` hold the frame motion at the end of the step; `damping_rate`
    /// [1/s] adds global velocity damping (settling only).
    void step(particles::ParticleSet& set, const FrameLoads& loads, double dt,
              double damping_rate = 0.0);

    /// Force and torque of the cargo on the tank walls at the end of the last step, about the
    /// tank-frame origin [N, N m, tank frame].
    const Wrench& wall_wrench() const { return wall_wrench_; }
    /// Largest particle-particle or particle-wall overlap at the last force evaluation [m].
    double max_overlap() const { return max_overlap_; }
    /// Number of particle-particle contacts at the last force evaluation.
    std::size_t contact_count() const { return contacts_; }
    /// Partners' shares at the last force evaluation that crossed into another thread's block
    /// (replay_cross_shares()); zero with one thread.
    std::size_t cross_share_count() const {
        std::size_t n = 0;
        for (const auto& c : cross_) n += c.size();
        return n;
    }
    /// Seconds spent in each stage since construction.
    const std::array<double, static_cast<int>(Stage::count)>& stage_seconds() const {
        return stage_seconds_;
    }
    const particles::NeighborGrid& neighbors() const { return grid_; }
    const ContactLawTable& law() const { return law_; }
    const DemConfig& config() const { return config_; }

    /// History for a checkpoint: pair springs and the positions the neighbour list was built at.
    std::vector<PairHistoryEntry> pair_history(const particles::ParticleSet& set) const;
    std::span<const Vec3> positions_at_build() const { return x_at_build_; }
    /// Restore what pair_history() and positions_at_build() returned, so that the next step is
    /// bit-for-bit the one an uninterrupted run would take.
    void restore(const particles::ParticleSet& set, std::span<const Vec3> positions_at_build,
                 const std::vector<PairHistoryEntry>& history);

  private:
    friend class ReferenceStep;  // the staged oracle runs its stages on this state

    /// Gravity and the frame's inertial loads of one step, as body_load() uses them.
    struct BodyLoad {
        Vec3 gravity;           ///< R^T g - a_O [m/s^2, tank frame]
        Vec3 angular_velocity;  ///< [rad/s, tank frame]
        Vec3 angular_acceleration;
        double damping_rate;  ///< [1/s]
        bool rotating;        ///< angular velocity or acceleration not zero
    };
    static BodyLoad body_load_of(const FrameLoads& loads, double damping_rate);

    // the stages of step(), each one parallel loop
    /// First half-kick and drift; true when a particle drifted past half the skin.
    bool kick_drift_and_test(particles::ParticleSet& set, double dt);
    /// The pair forces of the law in use (the SIMD batch over the half list).
    void pair_forces_batched(particles::ParticleSet& set, double dt);
    template <class Law, bool rolling, class Table>
    void add_pair_forces_batched(particles::ParticleSet& set, const Table& table, double dt);
    /// Walls, body forces, second half-kick (when `kick`) and the finite check, particle by
    /// particle.
    void per_particle_forces(particles::ParticleSet& set, const FrameLoads& loads, double dt,
                             double damping_rate, bool kick);
    template <class Law, bool rolling, bool kick, class Table>
    void per_particle_pass(particles::ParticleSet& set, const Table& table, const BodyLoad& load,
                           double dt);
    /// A partner's share of a pair force for a partner outside the owner's thread block.
    struct CrossShare {
        std::uint32_t partner;
        Vec3 force;       ///< on the owner [N]; the partner takes -force
        Vec3 arm_torque;  ///< -(n x F_t) [N]: torque on either particle / its radius
        Vec3 roll;        ///< rolling torque on the owner [N m]; the partner takes -roll
    };
    /// Where the partners' shares of one thread's pairs go: partners below `block_end` are the
    /// thread's own and take theirs at once, the others go to `cross`.
    struct PartnerSink {
        std::size_t block_end;
        std::vector<CrossShare>* cross;
    };
    template <bool rolling>
    void add_partner_share(particles::ParticleSet& set, const PartnerSink& sink, std::uint32_t j,
                           const Vec3& force, const Vec3& arm_torque, const Vec3& roll) const;
    /// Empty the cross-block buffers, one per thread.
    void prepare_cross_shares();
    /// Add the buffered cross-block shares, in descending owner order (the loop's sequence).
    template <bool rolling>
    void replay_cross_shares(particles::ParticleSet& set);
    /// The batched pair loop's buffers of one thread: the batch and each entry's slot, owner
    /// and partner (listed without a branch, so one past the last touching slot is written too).
    struct ThreadBatch {
        PairBatch batch;
        std::uint32_t slot[PairBatch::capacity];
        std::uint32_t owner[PairBatch::capacity];
        std::uint32_t partner[PairBatch::capacity];
    };
    template <bool rolling, class Table>
    void apply_batch(particles::ParticleSet& set, ThreadBatch& tb, const PartnerSink& sink,
                     const Table& table, double dt);

    // what one particle does in a stage (dem_step_stages.hpp): the production and the reference
    // steps call the same code, so both give the same bits
    void prefetch_wall_history(const particles::ParticleSet& set, std::uint32_t k) const;
    template <class Law, class Table>
    void wall_contacts(particles::ParticleSet& set, const Table& table, std::uint32_t i,
                       std::uint32_t k, double dt, Vec3& force, Vec3& torque);
    static void body_load(const particles::ParticleSet& set, std::size_t i, const BodyLoad& load,
                          Vec3& force, Vec3& torque);
    bool is_bad(const particles::ParticleSet& set, std::size_t i) const;
    [[noreturn]] void throw_bad(const particles::ParticleSet& set, std::size_t i,
                                Stage after) const;
    void sum_wall_wrench();

    /// The production step's parallel loops, each with its own partition of the particles.
    enum class Loop { kick_drift, pairs, per_particle, count };
    /// The particles [first, last) of thread `t` of `threads` in `loop`, from the loop's own
    /// WorkPartition: the loops weigh a particle differently (the kick is the same for all, the
    /// pair loop follows the row, the per-particle pass the walls), so one partition for all three
    /// left each loop unbalanced (docs/benchmarks.md).
    std::pair<std::size_t, std::size_t> block_of(Loop loop, int t, int threads,
                                                 std::size_t n) const;
    /// Equal shares for a new thread count, in every loop's partition.
    void prepare_shares(int threads);
    /// Every loop's shares moved by its threads' measured speed (WorkPartition::rebalance).
    void rebalance();
    /// Gap at the build beyond which a pair cannot touch now: 2 x the largest drift since the
    /// build, plus round-off (the slots are in gap order, so pair loops stop at the first).
    double scan_limit() const;
    void estimate_work(std::size_t n);

    // neighbour lists
    void reorder_and_rebuild(particles::ParticleSet& set);
    void rebuild_list(const particles::ParticleSet& set, std::span<const Vec3> x,
                      const std::vector<PairHistoryEntry>& history);
    void build_wall_candidates(const particles::ParticleSet& set, std::span<const Vec3> x);

    DemConfig config_;
    ContactLawTable law_;
    geometry::MeshContactGrid walls_;
    bool has_rolling_;
    particles::NeighborGrid grid_;
    std::vector<Vec3> x_at_build_;
    double max_drift2_ = 0.0;  ///< largest squared drift of a particle since the build [m^2]
    /// The pair loops' scan_limit() of this step; infinite (every slot) before the first step().
    double scan_limit_ = std::numeric_limits<double>::infinity();

    // per pair slot of the half list, indexed by slot
    std::vector<Vec3> spring_;  ///< tangential spring, owner's side [m]
    std::vector<ThreadBatch> batches_;  ///< one per thread (scratch space)
    std::vector<std::vector<CrossShare>> cross_;  ///< per thread: shares for the next blocks

    // per particle
    std::vector<Vec3> wall_force_;         ///< force of the particle on the walls [N]
    std::vector<Vec3> wall_moment_;        ///< its moment about the tank-frame origin [N m]
    std::vector<double> overlap_;          ///< largest overlap of the particle [m]
    std::vector<std::uint8_t> near_wall_;  ///< within radius + skin of a wall at the last rebuild
    static constexpr std::uint32_t far_from_walls = ~std::uint32_t{0};
    std::vector<std::uint32_t> wall_index_;  ///< position in near_wall_list_, or far_from_walls

    // per particle near a wall, from the last rebuild (a Verlet list of wall triangles)
    std::vector<std::uint32_t> near_wall_list_;        ///< the particles with near_wall_, ascending
    std::vector<std::uint32_t> wall_candidate_start_;  ///< CSR over near_wall_list_
    std::vector<std::uint32_t> wall_candidates_;  ///< triangles within radius + skin at rebuild
    bool clear_far_wall_history_ = false;         ///< the next wall stage empties the far histories

    /// One partition of the particles per parallel loop of step().
    std::array<WorkPartition, static_cast<int>(Loop::count)> partitions_;
    WorkPartition& partition(Loop loop) { return partitions_[static_cast<int>(loop)]; }

    Wrench wall_wrench_;
    double max_overlap_ = 0.0;
    std::size_t contacts_ = 0;
    std::array<double, static_cast<int>(Stage::count)> stage_seconds_{};
};

/// Time step [s] from the stiffest contact: `safety` x the law's own time scale over the materials
/// (Law::time_scale: the contact duration of the linear law, the Rayleigh time of Hertz).
double stable_time_step(const DemConfig& config, double min_radius, double safety);

}  // namespace cargodyn::dem
