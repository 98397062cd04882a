#include "cargodyn/dem/reference_step.hpp"

#include "cargodyn/dem/dem_step_stages.hpp"
#include "cargodyn/dem/tangential_spring.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace cargodyn::dem {

using particles::ParticleSet;

void ReferenceStep::step(DemStep& dem, ParticleSet& set, const FrameLoads& loads, double dt,
                         double damping_rate) const {
    dem.prepare_shares(omp_get_max_threads());
    {
        detail::StageTimer t(dem.stage_seconds_, Stage::integrate_first_half);
        integrate_first_half(set, dt);
    }
    {
        detail::StageTimer t(dem.stage_seconds_, Stage::update_neighbors);
        update_neighbors(dem, set);
    }
    compute_forces(dem, set, loads, dt, damping_rate);
    {
        detail::StageTimer t(dem.stage_seconds_, Stage::integrate_second_half);
        integrate_velocity_half(set, dt);
    }
    detail::StageTimer t(dem.stage_seconds_, Stage::check);
    check(dem, set, Stage::integrate_second_half);
}


void ReferenceStep::compute_forces(DemStep& dem, ParticleSet& set, const FrameLoads& loads,
                                   double dt, double damping_rate) const {
    std::visit(
        [&](const auto& table) {
            using Law = typename std::decay_t<decltype(table)>::law;
            {
                detail::StageTimer t(dem.stage_seconds_, Stage::pair_forces);
                if (pairs_ == ReferencePairs::batched)
                    dem.pair_forces_batched(set, dt);
                else if (dem.has_rolling_)
                    scalar_pair_forces<Law, true>(dem, set, table, dt);
                else
                    scalar_pair_forces<Law, false>(dem, set, table, dt);
            }
            detail::StageTimer t(dem.stage_seconds_, Stage::wall_forces);
            add_wall_forces<Law>(dem, set, table, dt);
        },
        dem.law_);
    detail::StageTimer t(dem.stage_seconds_, Stage::body_forces);
    add_body_forces(dem, set, loads, damping_rate);
}


void ReferenceStep::integrate_velocity_half(ParticleSet& set, double dt) {
    const std::size_t n = set.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        set.v[i] += (0.5 * dt / set.mass[i]) * set.force[i];
        set.omega[i] += (0.5 * dt / set.inertia[i]) * set.torque[i];
    }
}

void ReferenceStep::integrate_first_half(ParticleSet& set, double dt) {
    detail::kick_and_drift(set, dt);
}


void ReferenceStep::update_neighbors(DemStep& dem, ParticleSet& set) {
    if (dem.grid_.needs_rebuild(set.x)) dem.reorder_and_rebuild(set);
}


template <class Law, bool rolling, class Table>
void ReferenceStep::scalar_pair_forces(DemStep& dem, ParticleSet& set, const Table& table, double dt) {
    const std::size_t n = set.size();
    const auto offsets = dem.grid_.offsets();
    const auto partner = dem.grid_.partner();
    const Vec3* x = set.x.data();
    const Vec3* v = set.v.data();
    const Vec3* w = set.omega.data();
    const double* radius = set.radius.data();
    const double* mass = set.mass.data();
    const double* inertia = set.inertia.data();
    const std::uint16_t* material = set.material.data();
    Vec3* spring = dem.spring_.data();
    std::size_t contacts = 0;
    dem.overlap_.resize(n);
    dem.prepare_cross_shares();

    // one evaluation of the law per pair slot, owners in descending order: the owner sums its
    // share, the partner takes the opposite at once (dem.add_partner_share)
#pragma omp parallel reduction(+ : contacts)
    {
        const int thread = omp_get_thread_num();
        const auto [first, last] = dem.block_of(DemStep::Loop::pairs, thread, omp_get_num_threads(), n);
        const DemStep::PartnerSink sink{last, &dem.cross_[thread]};
        const WorkPartition::BusyTimer busy(dem.partition(DemStep::Loop::pairs));
        for (std::size_t i = last; i-- > first;) {
            double largest = 0.0;
            Vec3 f = Vec3::Zero(), t = Vec3::Zero();
            for (std::uint32_t s = offsets[i]; s < offsets[i + 1]; ++s) {
                const std::uint32_t j = partner[s];
                const Vec3 d = x[i] - x[j];
                const double range = radius[i] + radius[j];
                const double dist2 = d.squaredNorm();
                if (dist2 >= range * range) {
                    if (spring[s] != Vec3::Zero()) spring[s].setZero();
                    continue;
                }
                ++contacts;
                const double dist = std::sqrt(dist2);
                const Vec3 normal = d / dist;  // from j towards i
                const double overlap = range - dist;
                largest = std::max(largest, overlap);
                const double r_eff = radius[i] * radius[j] / range;
                const double m_eff = mass[i] * mass[j] / (mass[i] + mass[j]);
                const auto& p = table(material[i], material[j]);

                // relative velocity of i's contact point against j's
                const Vec3 v_rel =
                    v[i] - v[j] - (radius[i] * w[i] + radius[j] * w[j]).cross(normal);
                const double vn = v_rel.dot(normal);
                const Vec3 vt = v_rel - vn * normal;
                const auto normal_law = Law::evaluate(
                    p, NormalContact{overlap, dist, radius[i], radius[j], r_eff, m_eff, vn});
                const Vec3 ft = tangential_force(spring[s], normal, vt, normal_law.kt,
                                                 normal_law.ct, p.mu, normal_law.friction_load, dt);
                const Vec3 force = normal_law.normal_force * normal + ft;
                const Vec3 arm_torque = -normal.cross(ft);
                f += force;
                t += radius[i] * arm_torque;
                Vec3 roll = Vec3::Zero();
                if constexpr (rolling) {
                    const double i_eff = inertia[i] * inertia[j] / (inertia[i] + inertia[j]);
                    if (dt > 0.0)
                        roll = rolling_torque(w[i] - w[j], p.mu_roll, r_eff,
                                              normal_law.friction_load, i_eff, dt);
                    t += roll;
                }
                dem.add_partner_share<rolling>(set, sink, j, force, arm_torque, roll);
            }
            dem.overlap_[i] = largest;
            set.force[i] = f;
            set.torque[i] = t;
        }
    }
    dem.replay_cross_shares<rolling>(set);
    dem.contacts_ = contacts;
}


template <class Law, class Table>
void ReferenceStep::add_wall_forces(DemStep& dem, ParticleSet& set, const Table& table, double dt) {
    const std::size_t n = set.size();
    dem.overlap_.resize(n);
    const std::size_t m = dem.near_wall_list_.size();

    // only particles near a wall at the last rebuild can touch one (build_wall_candidates); the
    // others have zero wall force and, from the first wall stage after the rebuild, no history
    if (dem.clear_far_wall_history_) {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if (!dem.near_wall_[i]) set.wall_history[i].count = 0;
        dem.clear_far_wall_history_ = false;
    }
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t i = dem.near_wall_list_[k];
        dem.prefetch_wall_history(set, static_cast<std::uint32_t>(k));
        dem.wall_contacts<Law>(set, table, i, static_cast<std::uint32_t>(k), dt, set.force[i],
                           set.torque[i]);
    }
    dem.sum_wall_wrench();
    double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest)
    for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, dem.overlap_[i]);
    dem.max_overlap_ = largest;
}


void ReferenceStep::add_body_forces(DemStep& dem, ParticleSet& set, const FrameLoads& loads, double damping_rate) {
    const std::size_t n = set.size();
    const DemStep::BodyLoad load = dem.body_load_of(loads, damping_rate);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) dem.body_load(set, i, load, set.force[i], set.torque[i]);
}


void ReferenceStep::check(const DemStep& dem, const ParticleSet& set, Stage after) {
    const std::size_t n = set.size();
    std::size_t bad = n;
#pragma omp parallel for reduction(min : bad)
    for (std::size_t i = 0; i < n; ++i)
        if (dem.is_bad(set, i)) bad = std::min(bad, i);
    if (bad != n) dem.throw_bad(set, bad, after);
}


}  // namespace cargodyn::dem
