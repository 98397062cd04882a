// What one pair share, one particle's wall contacts and one particle's body load do in a step,
// shared by the production step (dem_step.cpp) and the reference step (reference_step.cpp), so
// that the two run the same operations in the same order and give the same bits. Internal to
// dem/: include it only from those two files.
#pragma once

#include "cargodyn/core/stage_timer.hpp"
#include "cargodyn/dem/dem_step.hpp"
#include "cargodyn/dem/tangential_spring.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <span>

namespace cargodyn::dem {

namespace detail {
using StageTimer = cargodyn::StageTimer<Stage>;
/// First half-kick and drift of every particle (velocity Verlet).
inline void kick_and_drift(particles::ParticleSet& set, double dt) {
    const std::size_t n = set.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        set.v[i] += (0.5 * dt / set.mass[i]) * set.force[i];
        set.omega[i] += (0.5 * dt / set.inertia[i]) * set.torque[i];
        set.x[i] += dt * set.v[i];
    }
}

}  // namespace detail

namespace detail {

/// The partner's share of a pair force, -F; the torque of the tangential force is -(n x F_t)
/// times the particle's own radius on both sides.
template <bool rolling>
[[gnu::always_inline]] inline void take_partner_share(particles::ParticleSet& set, std::uint32_t j,
                                                      const Vec3& force, const Vec3& arm_torque,
                                                      const Vec3& roll) {
    set.force[j] -= force;
    set.torque[j] += set.radius[j] * arm_torque;
    if constexpr (rolling) set.torque[j] -= roll;
}


}  // namespace detail

template <bool rolling>
[[gnu::always_inline]] inline void DemStep::add_partner_share(particles::ParticleSet& set,
                                                             const PartnerSink& sink,
                                                             std::uint32_t j, const Vec3& force,
                                                             const Vec3& arm_torque,
                                                             const Vec3& roll) const {
    if (j < sink.block_end) {
        detail::take_partner_share<rolling>(set, j, force, arm_torque, roll);
    } else {
        // the next thread's particle: it may be adding to it now
        sink.cross->push_back({j, force, arm_torque, roll});
    }
}

template <bool rolling>
void DemStep::replay_cross_shares(particles::ParticleSet& set) {
    // thread t's owners precede thread t + 1's, so the buffers in descending thread order, each
    // in its own (descending owner) order, continue every partner's sequence as one thread would
    for (std::size_t t = cross_.size(); t-- > 0;)
        for (const CrossShare& c : cross_[t])
            detail::take_partner_share<rolling>(set, c.partner, c.force, c.arm_torque, c.roll);
}


// not declared inline (a template needs no inline to live in a header): declared inline, GCC
// inlined it into the per-particle pass and the step at two threads took 4 % longer (20k bed,
// 0.0563 against 0.0544 us per particle-step, docs/benchmarks.md)
template <class Law, class Table>
void DemStep::wall_contacts(particles::ParticleSet& set, const Table& table, std::uint32_t i, std::uint32_t k,
                            double dt, Vec3& force, Vec3& torque) {
    constexpr int max_contacts = 8;
    geometry::WallContact contacts[max_contacts];
    const std::span<const std::uint32_t> candidates(
        wall_candidates_.data() + wall_candidate_start_[k],
        wall_candidate_start_[k + 1] - wall_candidate_start_[k]);
    const int found =
        walls_.find_contacts(set.x[i], set.radius[i], candidates, contacts, max_contacts);
    particles::WallHistory& old = set.wall_history[i];
    particles::WallHistory next;
    Vec3 on_wall = Vec3::Zero(), moment = Vec3::Zero();
    const auto& p = table(set.material[i], table.wall());

    for (int c = 0; c < found; ++c) {
        const geometry::WallContact& contact = contacts[c];
        if (contact.overlap <= 0.0) continue;
        overlap_[i] = std::max(overlap_[i], contact.overlap);

        // spring carried by the same feature last step, else a new contact
        Vec3 spring = Vec3::Zero();
        for (int h = 0; h < old.count; ++h)
            if (old.feature[h] == contact.feature) spring = old.spring[h];

        const Vec3& normal = contact.normal;  // from the wall towards the centre
        const Vec3 v_rel = set.v[i] - set.radius[i] * set.omega[i].cross(normal);
        const double vn = v_rel.dot(normal);
        const Vec3 vt = v_rel - vn * normal;
        const double r = set.radius[i];
        const auto normal_law = Law::evaluate(
            p, NormalContact{contact.overlap, r - contact.overlap, r, 0.0, r, set.mass[i], vn});
        const Vec3 ft = tangential_force(spring, normal, vt, normal_law.kt, normal_law.ct, p.mu,
                                         normal_law.friction_load, dt);
        const Vec3 f = normal_law.normal_force * normal + ft;
        force += f;
        torque += -set.radius[i] * normal.cross(ft);
        on_wall -= f;
        moment += contact.point.cross(-f);
        if (p.mu_roll > 0.0 && dt > 0.0) {
            // a pure couple on the particle; the wall takes its reaction
            const Vec3 roll = rolling_torque(set.omega[i], p.mu_roll, set.radius[i],
                                             normal_law.friction_load, set.inertia[i], dt);
            torque += roll;
            moment -= roll;
        }
        if (next.count < particles::WallHistory::capacity) {
            next.feature[next.count] = contact.feature;
            next.spring[next.count] = spring;
            ++next.count;
        }
    }
    old = next;
    wall_force_[i] = on_wall;
    wall_moment_[i] = moment;
}


[[gnu::always_inline]] inline void DemStep::body_load(const particles::ParticleSet& set, std::size_t i,
                                                     const BodyLoad& load, Vec3& force,
                                                     Vec3& torque) {
    // a_rel = f/m + R^T g - a_O - alpha x r - Omega x (Omega x r) - 2 Omega x v_rel
    // and for the spin relative to the frame: d(omega)/dt = T/I - alpha - Omega x omega
    if (!load.rotating) {  // the same terms without the ones that are zero (bar signs of zeros)
        force += set.mass[i] * (load.gravity - load.damping_rate * set.v[i]);
        torque += set.inertia[i] * (-(load.damping_rate * set.omega[i]));
        return;
    }
    const Vec3& omega = load.angular_velocity;
    const Vec3& alpha = load.angular_acceleration;
    const Vec3& r = set.x[i];
    const Vec3 a = load.gravity - alpha.cross(r) - omega.cross(omega.cross(r)) -
                   2.0 * omega.cross(set.v[i]) - load.damping_rate * set.v[i];
    force += set.mass[i] * a;
    torque +=
        set.inertia[i] * (-alpha - omega.cross(set.omega[i]) - load.damping_rate * set.omega[i]);
}


}  // namespace cargodyn::dem
