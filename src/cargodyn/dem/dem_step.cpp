#include "cargodyn/dem/dem_step.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/dem/tangential_spring.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

namespace cargodyn::dem {

using particles::ParticleSet;

const char* stage_name(Stage stage) {
    switch (stage) {
        case Stage::integrate_first_half: return "integrate_first_half";
        case Stage::update_neighbors: return "update_neighbors";
        case Stage::pair_forces: return "pair_forces";
        case Stage::wall_forces: return "wall_forces";
        case Stage::body_forces: return "body_forces";
        case Stage::integrate_second_half: return "integrate_second_half";
        case Stage::check: return "check";
        case Stage::count: break;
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

/// Times a stage into its slot on destruction.
class StageTimer {
public:
    StageTimer(std::array<double, static_cast<int>(Stage::count)>& slots, Stage s)
        : slot_(slots[static_cast<int>(s)]), start_(std::chrono::steady_clock::now()) {}
    ~StageTimer() {
        slot_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    double& slot_;
    std::chrono::steady_clock::time_point start_;
};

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
    update_neighbors(set);
    compute_forces(set, loads, 0.0, damping_rate);
}

void DemStep::step(ParticleSet& set, const FrameLoads& loads, double dt, double damping_rate) {
    {
        StageTimer t(stage_seconds_, Stage::integrate_first_half);
        integrate_first_half(set, dt);
    }
    {
        StageTimer t(stage_seconds_, Stage::update_neighbors);
        update_neighbors(set);
    }
    compute_forces(set, loads, dt, damping_rate);
    {
        StageTimer t(stage_seconds_, Stage::integrate_second_half);
        integrate_velocity_half(set, dt);
    }
    StageTimer t(stage_seconds_, Stage::check);
    check(set, Stage::integrate_second_half);
}

void DemStep::compute_forces(ParticleSet& set, const FrameLoads& loads, double dt,
                             double damping_rate) {
    std::visit(
        [&](const auto& table) {
            using Law = typename LawOf<std::decay_t<decltype(table)>>::type;
            {
                StageTimer t(stage_seconds_, Stage::pair_forces);
                if (has_rolling_)
                    add_pair_forces<Law, true>(set, table, dt);
                else
                    add_pair_forces<Law, false>(set, table, dt);
            }
            StageTimer t(stage_seconds_, Stage::wall_forces);
            add_wall_forces<Law>(set, table, dt);
        },
        law_);
    StageTimer t(stage_seconds_, Stage::body_forces);
    add_body_forces(set, loads, damping_rate);
}

void DemStep::integrate_velocity_half(ParticleSet& set, double dt) {
    const std::size_t n = set.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        set.v[i] += (0.5 * dt / set.mass[i]) * set.force[i];
        set.omega[i] += (0.5 * dt / set.inertia[i]) * set.torque[i];
    }
}

void DemStep::integrate_first_half(ParticleSet& set, double dt) {
    const std::size_t n = set.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        set.v[i] += (0.5 * dt / set.mass[i]) * set.force[i];
        set.omega[i] += (0.5 * dt / set.inertia[i]) * set.torque[i];
        set.x[i] += dt * set.v[i];
    }
}

void DemStep::update_neighbors(ParticleSet& set) {
    if (!grid_.needs_rebuild(set.x)) return;
    // keep the springs by particle identity across the re-sort and rebuild
    const auto history = pair_history(set);
    const auto order = grid_.cell_order(set.x);
    particles::permute(set, order);
    rebuild_list(set, set.x, history);
}

void DemStep::rebuild_list(const ParticleSet& set, std::span<const Vec3> x,
                           const std::vector<PairHistoryEntry>& history) {
    grid_.build(x, set.radius);
    x_at_build_.assign(x.begin(), x.end());
    const std::size_t slots = grid_.pair_count();
    spring_.assign(slots, Vec3::Zero());
    pair_.assign(slots, PairResult{});
    touching_.assign(slots, 0);
    pair_roll_.assign(has_rolling_ ? slots : 0, Vec3::Zero());

    // a particle farther than radius + skin from every wall cannot touch one before the next
    // rebuild (it moves less than skin / 2 until then): skip its wall query until then
    near_wall_.resize(set.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < set.size(); ++i) {
        geometry::WallContact c[8];
        near_wall_[i] = walls_.find_contacts(x[i], set.radius[i] + grid_.skin(), c, 8) > 0;
    }
    build_wall_candidates(set, x);

    std::vector<std::uint32_t> index_of_id(set.size());
    for (std::uint32_t i = 0; i < set.size(); ++i) index_of_id[set.id[i]] = i;
    const auto offsets = grid_.offsets();
    const auto partner = grid_.partner();
    for (const PairHistoryEntry& e : history) {
        if (e.owner_id >= set.size() || e.partner_id >= set.size()) continue;
        std::uint32_t i = index_of_id[e.owner_id], j = index_of_id[e.partner_id];
        Vec3 spring = e.spring;
        if (i > j) std::swap(i, j), spring = -spring;  // the spring seen from the other side
        const auto first = partner.begin() + offsets[i], last = partner.begin() + offsets[i + 1];
        const auto it = std::lower_bound(first, last, j);
        if (it != last && *it == j) spring_[it - partner.begin()] = spring;
    }
}

void DemStep::build_wall_candidates(const ParticleSet& set, std::span<const Vec3> x) {
    near_wall_list_.clear();
    for (std::uint32_t i = 0; i < set.size(); ++i)
        if (near_wall_[i]) near_wall_list_.push_back(i);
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

template <class Law, bool rolling, class Table>
void DemStep::add_pair_forces(ParticleSet& set, const Table& table, double dt) {
    const std::size_t n = set.size();
    const auto offsets = grid_.offsets();
    const auto partner = grid_.partner();
    const auto reverse_offsets = grid_.reverse_offsets();
    const auto reverse_position = grid_.reverse_position();
    const Vec3* x = set.x.data();
    const Vec3* v = set.v.data();
    const Vec3* w = set.omega.data();
    const double* radius = set.radius.data();
    const double* mass = set.mass.data();
    const double* inertia = set.inertia.data();
    const std::uint16_t* material = set.material.data();
    PairResult* pair = pair_.data();
    std::uint8_t* touching = touching_.data();
    Vec3* spring = spring_.data();
    Vec3* roll = pair_roll_.data();
    std::size_t contacts = 0;
    overlap_.resize(n);

    // one evaluation of the law per pair slot: the owner sums its share at once, the partner's
    // share is stored in transpose order (reverse_position) for the gather below
#pragma omp parallel for schedule(dynamic, 128) reduction(+ : contacts)
    for (std::size_t i = 0; i < n; ++i) {
        double largest = 0.0;
        Vec3 f = Vec3::Zero(), t = Vec3::Zero();
        for (std::uint32_t s = offsets[i]; s < offsets[i + 1]; ++s) {
            const std::uint32_t j = partner[s];
            const std::uint32_t k = reverse_position[s];
            const Vec3 d = x[i] - x[j];
            const double range = radius[i] + radius[j];
            const double dist2 = d.squaredNorm();
            if (dist2 >= range * range) {
                touching[k] = 0;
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
            const Vec3 v_rel = v[i] - v[j] - (radius[i] * w[i] + radius[j] * w[j]).cross(normal);
            const double vn = v_rel.dot(normal);
            const Vec3 vt = v_rel - vn * normal;
            const auto normal_law = Law::evaluate(p, overlap, r_eff, m_eff, vn);
            const Vec3 ft = tangential_force(spring[s], normal, vt, normal_law.kt, normal_law.ct,
                                             p.mu, normal_law.normal_force, dt);
            const PairResult result{normal_law.normal_force * normal + ft, -normal.cross(ft)};
            f += result.force;
            t += radius[i] * result.arm_torque;
            pair[k] = result;
            touching[k] = 1;
            if constexpr (rolling) {
                const double i_eff = inertia[i] * inertia[j] / (inertia[i] + inertia[j]);
                const Vec3 torque = dt > 0.0 ? rolling_torque(w[i] - w[j], p.mu_roll, r_eff,
                                                              normal_law.normal_force, i_eff, dt)
                                             : Vec3::Zero();
                t += torque;
                roll[k] = torque;
            }
        }
        overlap_[i] = largest;
        set.force[i] = f;
        set.torque[i] = t;
    }
    contacts_ = contacts;

    // gather the partner's share, -F, in a fixed order; the torque of the tangential force is
    // -(n x F_t) times the particle's own radius on both sides
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        Vec3 f = set.force[i], t = set.torque[i];
        for (std::uint32_t k = reverse_offsets[i]; k < reverse_offsets[i + 1]; ++k) {
            if (!touching[k]) continue;
            f -= pair[k].force;
            t += radius[i] * pair[k].arm_torque;
            if constexpr (rolling) t -= roll[k];
        }
        set.force[i] = f;
        set.torque[i] = t;
    }
}

template <class Law, class Table>
void DemStep::add_wall_forces(ParticleSet& set, const Table& table, double dt) {
    const std::size_t n = set.size();
    overlap_.resize(n);
    const std::size_t wall = table.wall();
    const std::size_t m = near_wall_list_.size();

    // only particles near a wall at the last rebuild can touch one (build_wall_candidates); the
    // others have zero wall force and, from the first wall stage after the rebuild, no history
    if (clear_far_wall_history_) {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if (!near_wall_[i]) set.wall_history[i].count = 0;
        clear_far_wall_history_ = false;
    }
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t i = near_wall_list_[k];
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
        const auto& p = table(set.material[i], wall);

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
            const auto normal_law =
                Law::evaluate(p, contact.overlap, set.radius[i], set.mass[i], vn);
            const Vec3 ft = tangential_force(spring, normal, vt, normal_law.kt, normal_law.ct,
                                             p.mu, normal_law.normal_force, dt);
            const Vec3 f = normal_law.normal_force * normal + ft;
            set.force[i] += f;
            set.torque[i] += -set.radius[i] * normal.cross(ft);
            on_wall -= f;
            moment += contact.point.cross(-f);
            if (p.mu_roll > 0.0 && dt > 0.0) {
                // a pure couple on the particle; the wall takes its reaction
                const Vec3 roll = rolling_torque(set.omega[i], p.mu_roll, set.radius[i],
                                                 normal_law.normal_force, set.inertia[i], dt);
                set.torque[i] += roll;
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

    // fixed-order sums: same bits for any thread count (the particles far from walls add zero)
    Wrench w;
    for (const std::uint32_t i : near_wall_list_) {
        w.force += wall_force_[i];
        w.torque += wall_moment_[i];
    }
    wall_wrench_ = w;
    double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest)
    for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, overlap_[i]);
    max_overlap_ = largest;
}

void DemStep::add_body_forces(ParticleSet& set, const FrameLoads& loads, double damping_rate) {
    const std::size_t n = set.size();
    const Vec3 g = loads.gravity_tank - loads.acceleration_tank;
    const Vec3& omega = loads.angular_velocity_tank;
    const Vec3& alpha = loads.angular_acceleration_tank;

    // a_rel = f/m + R^T g - a_O - alpha x r - Omega x (Omega x r) - 2 Omega x v_rel
    // and for the spin relative to the frame: d(omega)/dt = T/I - alpha - Omega x omega
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& r = set.x[i];
        const Vec3 a = g - alpha.cross(r) - omega.cross(omega.cross(r)) -
                       2.0 * omega.cross(set.v[i]) - damping_rate * set.v[i];
        set.force[i] += set.mass[i] * a;
        set.torque[i] +=
            set.inertia[i] * (-alpha - omega.cross(set.omega[i]) - damping_rate * set.omega[i]);
    }
}

void DemStep::check(const ParticleSet& set, Stage after) const {
    const std::size_t n = set.size();
    std::size_t bad = n;
#pragma omp parallel for reduction(min : bad)
    for (std::size_t i = 0; i < n; ++i)
        if (!set.x[i].allFinite() || !set.v[i].allFinite() || !set.omega[i].allFinite() ||
            overlap_[i] > config_.max_overlap_fraction * set.radius[i])
            bad = std::min(bad, i);
    if (bad == n) return;
    const auto& x = set.x[bad];
    if (!set.x[bad].allFinite() || !set.v[bad].allFinite() || !set.omega[bad].allFinite())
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
    const auto law = make_contact_law(config.law, config.materials);
    double dt = std::numeric_limits<double>::max();
    for (const Material& m : config.materials) {
        const double mass = m.density * 4.0 / 3.0 * std::numbers::pi * std::pow(min_radius, 3);
        if (std::holds_alternative<PairTable<LinearSpringDashpot::Pair>>(law)) {
            const auto p = LinearSpringDashpot::make_pair(m, m);
            dt = std::min(dt, safety * LinearSpringDashpot::contact_time(p, 0.5 * mass));
        } else {
            dt = std::min(dt, safety * HertzMindlin::rayleigh_time(min_radius, m.density,
                                                                   m.young_modulus,
                                                                   m.poisson_ratio));
        }
    }
    return dt;
}

}  // namespace cargodyn::dem
