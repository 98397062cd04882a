#include "cargodyn/dem/dem_step.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/dem/dem_step_stages.hpp"
#include "cargodyn/dem/tangential_spring.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <omp.h>

namespace cargodyn::dem {

using particles::ParticleSet;

const char* stage_name(Stage stage) {
    switch (stage) {
        case Stage::integrate_first_half:
            return "integrate_first_half";
        case Stage::update_neighbors:
            return "update_neighbors";
        case Stage::pair_forces:
            return "pair_forces";
        case Stage::wall_forces:
            return "wall_forces";
        case Stage::body_forces:
            return "body_forces";
        case Stage::integrate_second_half:
            return "integrate_second_half";
        case Stage::check:
            return "check";
        case Stage::per_particle_pass:
            return "per_particle_pass";
        case Stage::count:
            break;
    }
    return "?";
}

namespace {

double max_radius(const ParticleSet& set) {
    double r = 0.0;
    for (double ri : set.radius) r = std::max(r, ri);
    return r;
}

particles::NeighborGrid make_grid(const DemConfig& c, const geometry::TriangleMesh& mesh,
                                  double rmax, double skin) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
    Vec3 hi = -lo;
    for (const Vec3& p : mesh.vertices) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const double margin = c.domain_margin > 0.0 ? c.domain_margin : 2.0 * rmax;
    return {lo - Vec3::Constant(margin), hi + Vec3::Constant(margin), rmax, skin};
}

double skin_of(const DemConfig& c, double rmax) { return c.skin > 0.0 ? c.skin : 0.4 * rmax; }

}  // namespace

DemStep::DemStep(const DemConfig& config, const geometry::TriangleMesh& mesh,
                 const ParticleSet& set)
    : config_(config),
      law_(make_contact_law(config.law, config.materials)),
      // wall queries at list rebuilds use radius + skin (near_wall_)
      walls_(mesh, std::max(max_radius(set), 1e-12) + skin_of(config, max_radius(set))),
      has_rolling_(std::any_of(config.materials.begin(), config.materials.end(),
                               [](const Material& m) { return m.rolling_friction > 0.0; })),
      grid_(make_grid(config, mesh, std::max(max_radius(set), 1e-12),
                      skin_of(config, max_radius(set)))) {}

void DemStep::prime(ParticleSet& set, const FrameLoads& loads, double damping_rate) {
    prepare_shares(omp_get_max_threads());
    if (grid_.needs_rebuild(set.x)) reorder_and_rebuild(set);
    for (std::size_t i = 0; i < set.size(); ++i)
        max_drift2_ = std::max(max_drift2_, (set.x[i] - x_at_build_[i]).squaredNorm());
    {
        detail::StageTimer t(stage_seconds_, Stage::pair_forces);
        pair_forces_batched(set, 0.0);
    }
    detail::StageTimer t(stage_seconds_, Stage::per_particle_pass);
    per_particle_forces(set, loads, 0.0, damping_rate, false);
}

void DemStep::step(ParticleSet& set, const FrameLoads& loads, double dt, double damping_rate) {
    prepare_shares(omp_get_max_threads());
    bool moved = false;
    {
        // first half-kick and drift, and whether the neighbour lists still hold
        detail::StageTimer t(stage_seconds_, Stage::integrate_first_half);
        moved = kick_drift_and_test(set, dt);
    }
    if (moved) {
        detail::StageTimer t(stage_seconds_, Stage::update_neighbors);
        reorder_and_rebuild(set);
    }
    scan_limit_ = scan_limit();
    {
        detail::StageTimer t(stage_seconds_, Stage::pair_forces);
        pair_forces_batched(set, dt);
    }
    {
        // wall forces, body forces, second half-kick and the finite check, particle by particle
        detail::StageTimer t(stage_seconds_, Stage::per_particle_pass);
        per_particle_forces(set, loads, dt, damping_rate, true);
    }
    rebalance();
}

DemStep::BodyLoad DemStep::body_load_of(const FrameLoads& loads, double damping_rate) {
    const bool rotating = loads.angular_velocity_tank != Vec3::Zero() ||
                          loads.angular_acceleration_tank != Vec3::Zero();
    return {loads.gravity_tank - loads.acceleration_tank, loads.angular_velocity_tank,
            loads.angular_acceleration_tank, damping_rate, rotating};
}

void DemStep::pair_forces_batched(ParticleSet& set, double dt) {
    std::visit(
        [&](const auto& table) {
            using Law = typename std::decay_t<decltype(table)>::law;
            if (has_rolling_)
                add_pair_forces_batched<Law, true>(set, table, dt);
            else
                add_pair_forces_batched<Law, false>(set, table, dt);
        },
        law_);
}

void DemStep::per_particle_forces(ParticleSet& set, const FrameLoads& loads, double dt,
                                  double damping_rate, bool kick) {
    const BodyLoad load = body_load_of(loads, damping_rate);
    std::visit(
        [&](const auto& table) {
            using Law = typename std::decay_t<decltype(table)>::law;
            if (kick)
                has_rolling_ ? per_particle_pass<Law, true, true>(set, table, load, dt)
                             : per_particle_pass<Law, false, true>(set, table, load, dt);
            else
                has_rolling_ ? per_particle_pass<Law, true, false>(set, table, load, dt)
                             : per_particle_pass<Law, false, false>(set, table, load, dt);
        },
        law_);
}

bool DemStep::kick_drift_and_test(ParticleSet& set, double dt) {
    const std::size_t n = set.size();
    if (!grid_.built_for(n)) {
        detail::kick_and_drift(set, dt);
        return true;
    }
    double drift2 = 0.0;
#pragma omp parallel reduction(max : drift2)
    {
        const auto [first, last] =
            block_of(Loop::kick_drift, omp_get_thread_num(), omp_get_num_threads(), n);
        const WorkPartition::BusyTimer busy(partition(Loop::kick_drift));
        for (std::size_t i = first; i < last; ++i) {
            set.v[i] += (0.5 * dt / set.mass[i]) * set.force[i];
            set.omega[i] += (0.5 * dt / set.inertia[i]) * set.torque[i];
            set.x[i] += dt * set.v[i];
            drift2 = std::max(drift2, (set.x[i] - x_at_build_[i]).squaredNorm());
        }
    }
    max_drift2_ = std::max(max_drift2_, drift2);
    return drift2 > grid_.rebuild_drift2();
}

void DemStep::reorder_and_rebuild(ParticleSet& set) {
    // keep the springs by particle identity across the re-sort and rebuild
    const auto history = pair_history(set);
    const auto order = grid_.cell_order(set.x);
    particles::permute(set, order);
    rebuild_list(set, set.x, history);
}

void DemStep::rebuild_list(const ParticleSet& set, std::span<const Vec3> x,
                           const std::vector<PairHistoryEntry>& history) {
    grid_.build(x, set.radius, particles::NeighborGrid::SlotOrder::gap);
    x_at_build_.assign(x.begin(), x.end());
    // zero when the list is built at the current positions; after restore(), the drift since
    // the checkpoint's build
    max_drift2_ = 0.0;
    for (std::size_t i = 0; i < set.size(); ++i)
        max_drift2_ = std::max(max_drift2_, (set.x[i] - x[i]).squaredNorm());
    const std::size_t slots = grid_.pair_count();
    spring_.assign(slots, Vec3::Zero());

    // a particle farther than radius + skin from every wall cannot touch one before the next
    // rebuild (it moves less than skin / 2 until then): skip its wall query until then
    near_wall_.resize(set.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < set.size(); ++i) {
        geometry::WallContact c[8];
        near_wall_[i] = walls_.find_contacts(x[i], set.radius[i] + grid_.skin(), c, 8) > 0;
    }
    build_wall_candidates(set, x);
    estimate_work(set.size());

    std::vector<std::uint32_t> index_of_id(set.size());
    for (std::uint32_t i = 0; i < set.size(); ++i) index_of_id[set.id[i]] = i;
    // a slot beyond the scan limit cannot touch now (scan_limit()): the pair loop, which will
    // not visit it, would have let its spring go
    const double limit = scan_limit();
    const auto gap = grid_.gap();
    for (const PairHistoryEntry& e : history) {
        if (e.owner_id >= set.size() || e.partner_id >= set.size()) continue;
        std::uint32_t i = index_of_id[e.owner_id], j = index_of_id[e.partner_id];
        Vec3 spring = e.spring;
        if (i > j) std::swap(i, j), spring = -spring;  // the spring seen from the other side
        if (const std::size_t s = grid_.find_slot(i, j); s < slots && gap[s] <= limit)
            spring_[s] = spring;
    }
}

void DemStep::build_wall_candidates(const ParticleSet& set, std::span<const Vec3> x) {
    near_wall_list_.clear();
    wall_index_.assign(set.size(), far_from_walls);
    for (std::uint32_t i = 0; i < set.size(); ++i)
        if (near_wall_[i]) {
            wall_index_[i] = static_cast<std::uint32_t>(near_wall_list_.size());
            near_wall_list_.push_back(i);
        }
    clear_far_wall_history_ = true;
    wall_force_.assign(set.size(), Vec3::Zero());
    wall_moment_.assign(set.size(), Vec3::Zero());

    // the triangles within radius + skin now hold every triangle within radius of the centre
    // until the next rebuild (it moves less than skin / 2): MeshContactGrid::near_triangles.
    // Counted first, then filled, so the list is the same for any thread count.
    const std::size_t m = near_wall_list_.size();
    wall_candidate_start_.assign(m + 1, 0);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t i = near_wall_list_[k];
        wall_candidate_start_[k + 1] = static_cast<std::uint32_t>(
            walls_.near_triangles(x[i], set.radius[i] + grid_.skin(), nullptr, 0));
    }
    for (std::size_t k = 0; k < m; ++k) wall_candidate_start_[k + 1] += wall_candidate_start_[k];
    wall_candidates_.resize(wall_candidate_start_[m]);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t i = near_wall_list_[k];
        const std::uint32_t first = wall_candidate_start_[k];
        walls_.near_triangles(x[i], set.radius[i] + grid_.skin(), wall_candidates_.data() + first,
                              static_cast<int>(wall_candidate_start_[k + 1] - first));
    }
}

void DemStep::estimate_work(std::size_t n) {
    // per particle and loop: the kick is the same for all; the pair loop runs the particle's
    // row; the per-particle pass its own update and its wall triangles. The weights are rough,
    // read off the stage profile, not fitted: rebalance() corrects them.
    const auto offsets = grid_.offsets();
    for (WorkPartition& p : partitions_) p.work_prefix().assign(n + 1, 0.0);
    auto& kick = partition(Loop::kick_drift).work_prefix();
    auto& pairs = partition(Loop::pairs).work_prefix();
    auto& pass = partition(Loop::per_particle).work_prefix();
    for (std::size_t i = 0; i < n; ++i) {
        kick[i + 1] = kick[i] + 1.0;
        pairs[i + 1] = pairs[i] + 1.0 + (offsets[i + 1] - offsets[i]);
        double w = 2.0;
        if (const std::uint32_t k = wall_index_[i]; k != far_from_walls)
            w += 2.0 + 2.0 * (wall_candidate_start_[k + 1] - wall_candidate_start_[k]);
        pass[i + 1] = pass[i] + w;
    }
}

double DemStep::scan_limit() const {
    // two particles that each moved at most D since the build are at least their gap at the
    // build less 2 D apart; the margin covers the round-off of the gap and the distances
    return 2.0 * std::sqrt(max_drift2_) + 1e-9 * grid_.skin();
}

std::pair<std::size_t, std::size_t> DemStep::block_of(Loop loop, int t, int threads,
                                                      std::size_t n) const {
    return partitions_[static_cast<int>(loop)].block(t, threads, n);
}

void DemStep::prepare_shares(int threads) {
    for (WorkPartition& p : partitions_) p.prepare(threads);
}

void DemStep::rebalance() {
    for (WorkPartition& p : partitions_) p.rebalance();
}

std::vector<PairHistoryEntry> DemStep::pair_history(const ParticleSet& set) const {
    std::vector<PairHistoryEntry> out;
    const auto owner = grid_.owner();
    const auto partner = grid_.partner();
    for (std::size_t s = 0; s < spring_.size(); ++s)
        if (spring_[s] != Vec3::Zero())
            out.push_back({set.id[owner[s]], set.id[partner[s]], spring_[s]});
    return out;
}

void DemStep::restore(const ParticleSet& set, std::span<const Vec3> positions_at_build,
                      const std::vector<PairHistoryEntry>& history) {
    if (positions_at_build.size() != set.size())
        throw SimulationError(fmt::format(
            "restore: the checkpoint's neighbour-list positions are for {} particles, the set "
            "has {}",
            positions_at_build.size(), set.size()));
    rebuild_list(set, positions_at_build, history);
}

void DemStep::prepare_cross_shares() {
    if (cross_.size() < static_cast<std::size_t>(omp_get_max_threads()))
        cross_.resize(omp_get_max_threads());
    for (auto& c : cross_) c.clear();
}

template <class Law, bool rolling, class Table>
void DemStep::add_pair_forces_batched(ParticleSet& set, const Table& table, double dt) {
    const std::size_t n = set.size();
    overlap_.resize(n);
    if (batches_.size() < static_cast<std::size_t>(omp_get_max_threads()))
        batches_.resize(omp_get_max_threads());
    std::size_t contacts = 0;
    prepare_cross_shares();

    // the scalar loop's work in steps: the inputs of the touching slots of the thread's
    // particles are gathered into a batch without a branch (a branch on "touching" mispredicts
    // often), the law runs over the batch in SIMD, and apply_batch() adds the owners' and the
    // partners' shares in slot order, as the scalar loop does
#pragma omp parallel reduction(+ : contacts)
    {
        // local copies: the compiler then knows that the stores below do not change what
        // these read (restrict only where nothing else writes during the loop: apply_batch()
        // writes the springs, forces and overlaps)
        const std::uint32_t* __restrict offsets = grid_.offsets().data();
        const std::uint32_t* __restrict partner = grid_.partner().data();
        const double* __restrict gap = grid_.gap().data();
        const double limit = scan_limit_;
        const Vec3* __restrict x = set.x.data();
        const Vec3* __restrict v = set.v.data();
        const Vec3* __restrict w = set.omega.data();
        const double* __restrict radius = set.radius.data();
        const double* __restrict mass = set.mass.data();
        const std::uint16_t* __restrict material = set.material.data();
        const std::size_t materials = table.materials + 1;
        Vec3* spring = spring_.data();
        Vec3* force = set.force.data();
        Vec3* torque = set.torque.data();
        double* overlap = overlap_.data();

        const int thread = omp_get_thread_num();
        const auto [first, last] = block_of(Loop::pairs, thread, omp_get_num_threads(), n);
        const PartnerSink sink{last, &cross_[thread]};
        const WorkPartition::BusyTimer busy(partition(Loop::pairs));
        ThreadBatch& tb = batches_[thread];
        PairBatch& b = tb.batch;
        int listed = 0;
        const auto flush = [&] {
            b.size = listed;
            evaluate_pairs(b, law_, dt);
            apply_batch<rolling>(set, tb, sink, table, dt);
            contacts += static_cast<std::size_t>(listed);
            listed = 0;
        };
        for (std::size_t i = last; i-- > first;) {  // descending (add_partner_share)
            force[i].setZero();
            torque[i].setZero();
            overlap[i] = 0.0;
            const Vec3 xi = x[i], vi = v[i];
            const double ri = radius[i], mi = mass[i];
            const Vec3 spin_i = ri * w[i];
            const std::size_t pair_row = material[i] * materials;
            // slots in gap order: the first beyond the limit ends the row (scan_limit())
            for (std::uint32_t s = offsets[i]; s < offsets[i + 1] && gap[s] <= limit; ++s) {
                if (listed == PairBatch::capacity) flush();
                const std::uint32_t j = partner[s];
                const Vec3 d = xi - x[j];
                const double range = ri + radius[j];
                const double dist2 = d.squaredNorm();
                const bool touches = !(dist2 >= range * range);
                // the law's inputs, as the scalar loop computes them; written for every slot
                // visited (most touch, the scan stops at the drift limit) and kept if it touches
                const int e = listed;
                const Vec3 dv = vi - v[j];
                const Vec3 spin = spin_i + radius[j] * w[j];
                b.dx[e] = d.x(), b.dy[e] = d.y(), b.dz[e] = d.z();
                b.dist2[e] = dist2;
                b.ri[e] = ri, b.rj[e] = radius[j];
                b.mi[e] = mi, b.mj[e] = mass[j];
                b.vx[e] = dv.x(), b.vy[e] = dv.y(), b.vz[e] = dv.z();
                b.wx[e] = spin.x(), b.wy[e] = spin.y(), b.wz[e] = spin.z();
                b.sx[e] = spring[s].x(), b.sy[e] = spring[s].y(), b.sz[e] = spring[s].z();
                b.pair_index[e] = static_cast<std::uint32_t>(pair_row + material[j]);
                tb.slot[e] = s;
                tb.owner[e] = static_cast<std::uint32_t>(i);
                tb.partner[e] = j;
                listed += touches;
                // a spring outlives its contact only until the next evaluation
                const Vec3& sp = spring[s];
                const bool loaded = (sp.x() != 0.0) | (sp.y() != 0.0) | (sp.z() != 0.0);
                if (!touches & loaded) spring[s].setZero();
            }
        }
        if (listed > 0) flush();
    }
    replay_cross_shares<rolling>(set);
    contacts_ = contacts;
}

template <bool rolling, class Table>
void DemStep::apply_batch(ParticleSet& set, ThreadBatch& tb, const PartnerSink& sink,
                          const Table& table, double dt) {
    const PairBatch& b = tb.batch;
    // entries are in slot order, so each particle sums its shares in the scalar loop's order
    for (int e = 0; e < b.size; ++e) {
        const std::uint32_t s = tb.slot[e], i = tb.owner[e], j = tb.partner[e];
        const Vec3 force(b.fx[e], b.fy[e], b.fz[e]), arm_torque(b.ax[e], b.ay[e], b.az[e]);
        spring_[s] = Vec3(b.sx[e], b.sy[e], b.sz[e]);
        set.force[i] += force;
        set.torque[i] += set.radius[i] * arm_torque;
        overlap_[i] = std::max(overlap_[i], b.overlap[e]);
        Vec3 roll = Vec3::Zero();
        if constexpr (rolling) {
            const auto& p = table(set.material[i], set.material[j]);
            const double r_eff = set.radius[i] * set.radius[j] / (set.radius[i] + set.radius[j]);
            const double i_eff =
                set.inertia[i] * set.inertia[j] / (set.inertia[i] + set.inertia[j]);
            if (dt > 0.0)
                roll = rolling_torque(set.omega[i] - set.omega[j], p.mu_roll, r_eff,
                                      b.friction_load[e], i_eff, dt);
            set.torque[i] += roll;
        }
        add_partner_share<rolling>(set, sink, j, force, arm_torque, roll);
    }
}

void DemStep::prefetch_wall_history(const ParticleSet& set, std::uint32_t k) const {
    // the particles near a wall are a few apart in the order (one in three in a shallow bed
    // sorted along its length), too irregular for the hardware prefetcher, and the history is
    // the first thing wall_contacts() reads: its load took half of wall_contacts()' samples
    // (docs/benchmarks.md). Fetch the history of the one `ahead` places on, both cache lines.
    constexpr std::uint32_t ahead = 4;
    if (k + ahead >= near_wall_list_.size()) return;
    const auto* h = reinterpret_cast<const char*>(&set.wall_history[near_wall_list_[k + ahead]]);
    __builtin_prefetch(h);
    __builtin_prefetch(h + sizeof(particles::WallHistory) - 1);
}

void DemStep::sum_wall_wrench() {
    // fixed-order sums: same bits for any thread count (the particles far from walls add zero)
    Wrench w;
    for (const std::uint32_t i : near_wall_list_) {
        w.force += wall_force_[i];
        w.torque += wall_moment_[i];
    }
    wall_wrench_ = w;
}

template <class Law, bool rolling, bool kick, class Table>
void DemStep::per_particle_pass(ParticleSet& set, const Table& table, const BodyLoad& load,
                                double dt) {
    const std::size_t n = set.size();
    const bool clear_far_history = clear_far_wall_history_;
    double largest = 0.0;
    std::size_t bad = n;
    // the same operations in the same order as the reference step's add_wall_forces,
    // add_body_forces, integrate_velocity_half and check, one particle at a time
#pragma omp parallel reduction(max : largest) reduction(min : bad)
    {
        const auto [first, last] =
            block_of(Loop::per_particle, omp_get_thread_num(), omp_get_num_threads(), n);
        const WorkPartition::BusyTimer busy(partition(Loop::per_particle));
        for (std::size_t i = first; i < last; ++i) {
            Vec3 f = set.force[i], t = set.torque[i];
            if (const std::uint32_t k = wall_index_[i]; k != far_from_walls) {
                prefetch_wall_history(set, k);
                wall_contacts<Law>(set, table, static_cast<std::uint32_t>(i), k, dt, f, t);
            } else if (clear_far_history)
                set.wall_history[i].count = 0;
            body_load(set, i, load, f, t);
            set.force[i] = f;
            set.torque[i] = t;
            if constexpr (kick) {
                set.v[i] += (0.5 * dt / set.mass[i]) * f;
                set.omega[i] += (0.5 * dt / set.inertia[i]) * t;
            }
            largest = std::max(largest, overlap_[i]);
            if (is_bad(set, i)) bad = std::min(bad, i);
        }
    }
    clear_far_wall_history_ = false;
    max_overlap_ = largest;
    sum_wall_wrench();
    if (bad != n) throw_bad(set, bad, Stage::integrate_second_half);
}

bool DemStep::is_bad(const ParticleSet& set, std::size_t i) const {
    // one test instead of nine: a sum is finite only when every term is (or overflows, which is
    // as bad); throw_bad() then says which
    const double sum = set.x[i].sum() + set.v[i].sum() + set.omega[i].sum();
    return !std::isfinite(sum) | (overlap_[i] > config_.max_overlap_fraction * set.radius[i]);
}

void DemStep::throw_bad(const ParticleSet& set, std::size_t bad, Stage after) const {
    const auto& x = set.x[bad];
    const bool overlapping = overlap_[bad] > config_.max_overlap_fraction * set.radius[bad];
    if (!set.x[bad].allFinite() || !set.v[bad].allFinite() || !set.omega[bad].allFinite() ||
        !overlapping)  // non-finite, or finite values whose sum overflows (is_bad)
        throw SimulationError(fmt::format(
            "non-finite state after stage '{}' for particle {} (x = [{}, {}, {}] m, v = [{}, "
            "{}, {}] m/s); the time step may be too large for the contact stiffness",
            stage_name(after), set.id[bad], x.x(), x.y(), x.z(), set.v[bad].x(), set.v[bad].y(),
            set.v[bad].z()));
    throw SimulationError(fmt::format(
        "runaway overlap after stage '{}': particle {} at [{:.4g}, {:.4g}, {:.4g}] m overlaps "
        "by {:.3g} m, more than {} x its radius {:.3g} m; stiffen the contact or shorten the "
        "time step",
        stage_name(after), set.id[bad], x.x(), x.y(), x.z(), overlap_[bad],
        config_.max_overlap_fraction, set.radius[bad]));
}

double stable_time_step(const DemConfig& config, double min_radius, double safety) {
    // each law states its own time scale (Law::time_scale): a law without one does not compile,
    // rather than being stepped at another law's scale
    return std::visit(
        [&](const auto& table) {
            using Law = typename std::decay_t<decltype(table)>::law;
            double dt = std::numeric_limits<double>::max();
            for (const Material& m : config.materials) dt = std::min(dt, safety * Law::time_scale(m, m.parameters<Law>(), min_radius));
            return dt;
        },
        make_contact_law(config.law, config.materials));
}

}  // namespace cargodyn::dem
