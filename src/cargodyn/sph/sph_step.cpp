#include "cargodyn/sph/sph_step.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/core/stage_timer.hpp"
#include "cargodyn/sph/boundary_particles.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace cargodyn::sph {

using particles::ParticleSet;

const char* stage_name(Stage stage) {
    switch (stage) {
        case Stage::update_neighbors: return "update_neighbors";
        case Stage::pair_rates: return "pair_rates";
        case Stage::wall_forces: return "wall_forces";
        case Stage::body_forces: return "body_forces";
        case Stage::integrate: return "integrate";
        case Stage::check: return "check";
        case Stage::count: break;
    }
    return "?";
}

namespace {
constexpr std::string_view verlet_keyword = "verlet";
constexpr std::string_view predictor_corrector_keyword = "predictor_corrector";
}  // namespace

std::vector<std::string_view> integrator_keywords() {
    return {verlet_keyword, predictor_corrector_keyword};
}

void SphConfig::validate() const {
    auto require = [](bool ok, const char* key, double value, const char* expected) {
        if (!ok)
            throw SimulationError(
                fmt::format("SPH: {} = {} is out of range, expected {}", key, value, expected));
    };
    require(spacing > 0.0 && std::isfinite(spacing), "spacing", spacing, "> 0 m");
    require(density > 0.0, "density", density, "> 0 kg/m^3");
    require(speed_of_sound > 0.0, "speed_of_sound", speed_of_sound, "> 0 m/s");
    require(gamma >= 1.0, "gamma", gamma, ">= 1");
    require(smoothing_ratio >= 1.0 && smoothing_ratio <= 2.5, "smoothing_ratio", smoothing_ratio,
            "in [1, 2.5]");
    require(artificial_viscosity >= 0.0, "artificial_viscosity", artificial_viscosity, ">= 0");
    require(kinematic_viscosity >= 0.0, "kinematic_viscosity", kinematic_viscosity, ">= 0 m^2/s");
    require(density_diffusion >= 0.0 && density_diffusion <= 1.0, "density_diffusion",
            density_diffusion, "in [0, 1]");
    require(courant > 0.0 && courant <= 0.5, "courant", courant, "in (0, 0.5]");
    require(penalty().wall_stiffness_factor > 0.0, "wall_stiffness_factor",
            penalty().wall_stiffness_factor, "> 0");
    require(penalty().wall_damping_ratio >= 0.0, "wall_damping_ratio",
            penalty().wall_damping_ratio, ">= 0");
    require(skin_fraction > 0.0 && skin_fraction <= 1.0, "skin_fraction", skin_fraction,
            "in (0, 1]");
    const auto integrators = integrator_keywords();
    if (std::find(integrators.begin(), integrators.end(), integrator) == integrators.end())
        throw SimulationError(fmt::format("SPH: unknown integrator '{}', expected one of: {}",
                                          integrator, fmt::join(integrators, ", ")));
    if (!with_wall_method(wall, []<class>() {}))
        throw SimulationError(fmt::format("SPH: unknown wall method '{}', expected one of: {}",
                                          wall, fmt::join(wall_method_keywords(), ", ")));
}

namespace {

particles::NeighborGrid make_grid(const SphConfig& c, const geometry::TriangleMesh& mesh,
                                  double support) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
    Vec3 hi = -lo;
    for (const Vec3& p : mesh.vertices) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const double margin = c.domain_margin > 0.0 ? c.domain_margin : 1.5 * support;
    return {lo - Vec3::Constant(margin), hi + Vec3::Constant(margin), 0.5 * support,
            c.skin_fraction * support};
}


const SphConfig& validated(const SphConfig& c) {
    c.validate();
    return c;
}

}  // namespace

static BoundaryParticles boundary_for(const SphConfig& c, const geometry::TriangleMesh& mesh,
                               double support) {
    if (c.wall != BoundaryParticles::keyword) return {};
    // layers as thick as the kernel support
    return sample_boundary(mesh, c.spacing, support);
}

SphStep::SphStep(const SphConfig& config, const geometry::TriangleMesh& mesh)
    : config_(validated(config)),
      kernel_(make_kernel(config.kernel, config.smoothing_length())),
      eos_{config.density, config.speed_of_sound, config.gamma},
      wall_(PenaltyWall::make(config.spacing, config.density, config.speed_of_sound,
                              config.penalty().wall_stiffness_factor,
                              config.penalty().wall_damping_ratio)),
      particles_wall_(config.wall == BoundaryParticles::keyword),
      verlet_(config.integrator == verlet_keyword),
      // with boundary particles the penalty is a backstop at a quarter spacing that stops a fast
      // particle from crossing the wall
      walls_(mesh, particles_wall_ ? 0.25 * config.spacing : wall_.radius),
      boundary_(boundary_for(config, mesh, support_radius(kernel_))),
      grid_(make_grid(config, mesh, support_radius(kernel_))),
      boundary_list_(boundary_.x, (1.0 + config.skin_fraction) * support_radius(kernel_)) {
    if (particles_wall_) wall_.radius = 0.25 * config.spacing;
    boundary_p_.assign(boundary_.size(), 0.0);
    boundary_rho_.assign(boundary_.size(), config.density);
}

void SphStep::prime(ParticleSet& set, FluidState& fluid, const FrameLoads& loads,
                    double damping_rate) {
    if (fluid.size() != set.size())
        throw SimulationError(fmt::format(
            "SPH: the fluid state has {} densities for {} particles", fluid.size(), set.size()));
    const double range = 0.5 * support_radius(kernel_);
    std::fill(set.radius.begin(), set.radius.end(), range);
    evaluate(set, fluid, loads, damping_rate, true);
}

StepMemory SphStep::memory() const {
    const auto built = grid_.built_positions();
    return {acc_, drho_, wrench_, stable_dt_, {built.begin(), built.end()}};
}

void SphStep::resume(ParticleSet& set, const FluidState& fluid, StepMemory memory) {
    const std::size_t n = set.size();
    if (memory.acceleration.size() != n || memory.density_rate.size() != n ||
        memory.built_positions.size() != n || fluid.size() != n)
        throw SimulationError(fmt::format(
            "SPH: resuming {} particles ({} densities) from the rates of {} and {} and {} list "
            "positions", n, fluid.size(), memory.acceleration.size(), memory.density_rate.size(),
            memory.built_positions.size()));
    std::fill(set.radius.begin(), set.radius.end(), 0.5 * support_radius(kernel_));
    // the lists as they were: built at the same positions in the same order
    grid_.build(memory.built_positions, set.radius);
    if (particles_wall_) boundary_list_.build(memory.built_positions);
    acc_ = std::move(memory.acceleration);
    drho_ = std::move(memory.density_rate);
    wrench_ = memory.wall_wrench;
    stable_dt_ = memory.stable_time_step;
}

void SphStep::step(ParticleSet& set, FluidState& fluid, const FrameLoads& mid,
                   const FrameLoads& end, double dt, double damping_rate) {
    if (verlet_)
        step_verlet(set, fluid, end, dt, damping_rate);
    else
        step_predictor_corrector(set, fluid, mid, end, dt, damping_rate);
    StageTimer<Stage> t(stage_seconds_, Stage::check);
    check(set, fluid, Stage::integrate);
}

void SphStep::step_verlet(ParticleSet& set, FluidState& fluid, const FrameLoads& end, double dt,
                          double damping_rate) {
    const std::size_t n = set.size();
    const double half = 0.5 * dt;
    // re-sort at the step start, where the start rates are the only other per-particle data;
    // a rebuild the drift of this step makes necessary happens in place in the evaluation
    {
        StageTimer<Stage> t(stage_seconds_, Stage::update_neighbors);
        if (grid_.needs_rebuild(set.x)) {
            const auto order = grid_.cell_order(set.x);
            permute(set, fluid, order);
            particles::permute_array(acc_, order);
            particles::permute_array(drho_, order);
            grid_.build(set.x, set.radius);
            if (particles_wall_) boundary_list_.build(set.x);
        }
    }

    // kick and drift with the start rates; the end rates are evaluated at the end position with
    // the velocity and density predicted by the start rates (sph.md, eq. V1)
    v0_.resize(n), rho0_.resize(n);
    {
        StageTimer<Stage> t(stage_seconds_, Stage::integrate);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            v0_[i] = set.v[i] + half * acc_[i];
            rho0_[i] = fluid.density[i] + half * drho_[i];
            set.x[i] += dt * v0_[i];
            set.v[i] = v0_[i] + half * acc_[i];
            fluid.density[i] = rho0_[i] + half * drho_[i];
        }
    }
    const Wrench start = wrench_;
    evaluate(set, fluid, end, damping_rate, false);
    // the fluid took the impulse dt (W^n + W^{n+1}) / 2 from the walls
    step_wrench_.force = 0.5 * (start.force + wrench_.force);
    step_wrench_.torque = 0.5 * (start.torque + wrench_.torque);

    // the closing kick with the end rates (sph.md, eq. V2)
    StageTimer<Stage> t(stage_seconds_, Stage::integrate);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        set.v[i] = v0_[i] + half * acc_[i];
        fluid.density[i] = rho0_[i] + half * drho_[i];
    }
}

void SphStep::step_predictor_corrector(ParticleSet& set, FluidState& fluid,
                                       const FrameLoads& mid, const FrameLoads& end, double dt,
                                       double damping_rate) {
    const std::size_t n = set.size();
    x0_.resize(n), v0_.resize(n), rho0_.resize(n);
    const double half = 0.5 * dt;

    // predictor: half a step with the rates of the start state (sph.md, eq. 10)
    {
        StageTimer<Stage> t(stage_seconds_, Stage::integrate);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            x0_[i] = set.x[i], v0_[i] = set.v[i], rho0_[i] = fluid.density[i];
            set.x[i] += half * set.v[i];
            set.v[i] += half * acc_[i];
            fluid.density[i] += half * drho_[i];
        }
    }

    // midpoint rates; their wall wrench is the step's
    evaluate(set, fluid, mid, damping_rate, false);
    step_wrench_ = wrench_;

    // corrector and final extrapolation phi^{n+1} = 2 phi^{n+1/2} - phi^n (sph.md, eq. 11)
    {
        StageTimer<Stage> t(stage_seconds_, Stage::integrate);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3 v_half = v0_[i] + half * acc_[i];
            set.x[i] = x0_[i] + dt * v_half;
            set.v[i] = v0_[i] + dt * acc_[i];
            fluid.density[i] = rho0_[i] + dt * drho_[i];
        }
    }

    // rates of the end state: the next predictor and the next step size
    evaluate(set, fluid, end, damping_rate, true);
}

void SphStep::evaluate(ParticleSet& set, FluidState& fluid, const FrameLoads& loads,
                       double damping_rate, bool may_sort) {
    {
        StageTimer<Stage> t(stage_seconds_, Stage::update_neighbors);
        update_neighbors(set, fluid, may_sort);
    }
    const Vec3 g_eff = loads.gravity_tank - loads.acceleration_tank;
    {
        StageTimer<Stage> t(stage_seconds_, Stage::pair_rates);
        std::visit([&](const auto& k) { pair_rates(set, fluid, k, g_eff); }, kernel_);
    }
    {
        StageTimer<Stage> t(stage_seconds_, Stage::wall_forces);
        if (particles_wall_)
            std::visit(
                [&](const auto& k) {
                    boundary_pressure(set, fluid, k, loads);
                    boundary_rates(set, fluid, k);
                },
                kernel_);
        wall_forces(set);
    }
    {
        StageTimer<Stage> t(stage_seconds_, Stage::body_forces);
        body_forces(set, loads, damping_rate);
    }
    ++evaluations_;
}

void SphStep::update_neighbors(ParticleSet& set, FluidState& fluid, bool may_sort) {
    if (!grid_.needs_rebuild(set.x)) return;
    if (may_sort) permute(set, fluid, grid_.cell_order(set.x));
    grid_.build(set.x, set.radius);
    if (particles_wall_) boundary_list_.build(set.x);
}

template <class K>
void SphStep::pair_rates(const ParticleSet& set, const FluidState& fluid, const K& kernel,
                         const Vec3& g_eff) {
    const std::size_t n = set.size();
    const auto offsets = grid_.offsets();
    const auto partner = grid_.partner();
    const auto reverse_offsets = grid_.reverse_offsets();
    const auto reverse_partner = grid_.reverse_partner();
    const Vec3* x = set.x.data();
    const Vec3* v = set.v.data();
    const double* rho = fluid.density.data();
    const double* mass = set.mass.data();
    const std::uint16_t* region = set.material.data();

    pressure_.resize(n);
    acc_.resize(n);
    drho_.resize(n);
    wall_force_.assign(n, Vec3::Zero());
    wall_moment_.assign(n, Vec3::Zero());
    pressure_term_.resize(n);
    volume_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        pressure_[i] = eos_.pressure(rho[i]);
        pressure_term_[i] = pressure_[i] / (rho[i] * rho[i]);
        volume_[i] = mass[i] / rho[i];
    }
    const double* p_term = pressure_term_.data();
    const double* volume = volume_.data();

    const double h = kernel.smoothing_length;
    const double support2 = kernel.support_radius * kernel.support_radius;
    const double eta2 = 0.01 * h * h;
    const double c0 = eos_.speed_of_sound;
    const double alpha = config_.artificial_viscosity;
    const double nu = config_.kinematic_viscosity;
    const double diffusion = 2.0 * config_.density_diffusion * h * c0;
    const Vec3 hydrostatic = eos_.reference_density * g_eff / (c0 * c0);  // sph.md, eq. 8
    double max_mu = 0.0;

    // the pair terms of i with every neighbour j, from i's side (sph.md, eqs. 3-8). Each pair is
    // evaluated from both sides; the terms are antisymmetric to the last bit (r, v_ij and
    // rho_j - rho_i change sign exactly, the sums are commutative), so momentum is conserved as
    // with a scatter, while the rows stay independent: no per-pair storage, no gather, the same
    // bits for any thread count
#pragma omp parallel for schedule(dynamic, 128) reduction(max : max_mu)
    for (std::size_t i = 0; i < n; ++i) {
        Vec3 a = Vec3::Zero();
        double d = 0.0;
        auto add = [&](std::uint32_t j) {
            const Vec3 r = x[i] - x[j];
            const double r2 = r.squaredNorm();
            if (r2 >= support2 || region[i] != region[j]) return;
            const double f = kernel.gradient_factor(std::sqrt(r2));  // grad_i W_ij = f r
            const Vec3 vij = v[i] - v[j];
            const double vr = vij.dot(r);
            const double mu = h * vr / (r2 + eta2);
            max_mu = std::max(max_mu, std::abs(mu));

            // pressure and Monaghan artificial viscosity, eqs. 4-5
            double coefficient = p_term[i] + p_term[j];
            if (vr < 0.0) coefficient -= alpha * c0 * mu / (0.5 * (rho[i] + rho[j]));
            Vec3 g = (coefficient * f) * r;

            // laminar viscosity, eq. 6 (Morris 1997 in the form of Lo & Shao 2002)
            if (nu > 0.0) g -= (4.0 * nu * f * r2 / ((rho[i] + rho[j]) * (r2 + eta2))) * vij;
            a -= mass[j] * g;

            // continuity, eq. 3, and delta-SPH diffusion with the hydrostatic part removed, eq. 8
            const double psi = diffusion * (rho[j] - rho[i] + hydrostatic.dot(r)) * f;
            d += mass[j] * (f * vr) - volume[j] * psi;
        };
        for (std::uint32_t s = offsets[i]; s < offsets[i + 1]; ++s) add(partner[s]);
        for (std::uint32_t k = reverse_offsets[i]; k < reverse_offsets[i + 1]; ++k)
            add(reverse_partner[k]);
        acc_[i] = a;
        drho_[i] = d;
    }
    max_mu_ = max_mu;
}

template <class K>
void SphStep::boundary_pressure(const ParticleSet& set, const FluidState& fluid, const K& kernel,
                                const FrameLoads& loads) {
    const auto offsets = boundary_list_.reverse_offsets();
    const auto fluid_of = boundary_list_.reverse_fluid();
    const Vec3 g = loads.gravity_tank - loads.acceleration_tank;
    const Vec3& omega = loads.angular_velocity_tank;
    const Vec3& alpha = loads.angular_acceleration_tank;
    const double support2 = kernel.support_radius * kernel.support_radius;

    // Adami et al. 2012, eq. 27: p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf) /
    // sum_f W_wf over the fluid neighbours f of w, with g - a_w the body field of the frame at x_w
    // (sph.md, eq. W5)
#pragma omp parallel for schedule(static)
    for (std::size_t w = 0; w < boundary_.size(); ++w) {
        const Vec3& xw = boundary_.x[w];
        const Vec3 body = g - alpha.cross(xw) - omega.cross(omega.cross(xw));
        double sum_w = 0.0, sum_p = 0.0, sum_rho_r = 0.0;
        for (std::uint32_t k = offsets[w]; k < offsets[w + 1]; ++k) {
            const std::uint32_t f = fluid_of[k];
            if (set.material[f] != boundary_.region[w]) continue;
            const Vec3 r = xw - set.x[f];
            const double r2 = r.squaredNorm();
            if (r2 >= support2) continue;
            const double wk = kernel.value(std::sqrt(r2));
            sum_w += wk;
            sum_p += pressure_[f] * wk;
            sum_rho_r += fluid.density[f] * wk * body.dot(r);
        }
        // no fluid nearby, or suction: a wall does not pull the fluid
        const double p = sum_w > 0.0 ? std::max(0.0, (sum_p + sum_rho_r) / sum_w) : 0.0;
        boundary_p_[w] = p;
        boundary_rho_[w] = p > 0.0 ? eos_.density(p) : eos_.reference_density;
    }
}

template <class K>
void SphStep::boundary_rates(const ParticleSet& set, const FluidState& fluid, const K& kernel) {
    const std::size_t n = set.size();
    const auto offsets = boundary_list_.offsets();
    const auto partner = boundary_list_.partner();
    const double h = kernel.smoothing_length;
    const double support2 = kernel.support_radius * kernel.support_radius;
    const double eta2 = 0.01 * h * h;
    const double c0 = eos_.speed_of_sound;
    // the viscous terms scaled by the wall's share: 1 no-slip, 0 free slip (sph.md, eq. W7)
    const double wall_share =
        std::get<BoundaryParticles::Parameters>(config_.wall_parameters).wall_viscosity_factor;
    const double alpha = wall_share * config_.artificial_viscosity;
    const double nu = wall_share * config_.kinematic_viscosity;
    const double volume = config_.spacing * config_.spacing * config_.spacing;
    double max_mu = max_mu_;

    // fluid-boundary pairs: the pair terms of pair_rates with the boundary particle at rest in
    // the tank frame (v_w = 0: no-slip for the viscous terms at share 1), its pressure from
    // eq. 27 and no density diffusion; the reaction acts on the tank at x_w (sph.md, eq. W6)
#pragma omp parallel for schedule(dynamic, 128) reduction(max : max_mu)
    for (std::size_t i = 0; i < n; ++i) {
        const double rho_i = fluid.density[i];
        const double pi_term = pressure_[i] / (rho_i * rho_i);
        const Vec3& vi = set.v[i];
        Vec3 a = Vec3::Zero(), moment = Vec3::Zero();
        double d = 0.0;
        for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
            const std::uint32_t w = partner[k];
            if (boundary_.region[w] != set.material[i]) continue;
            const Vec3 r = set.x[i] - boundary_.x[w];
            const double r2 = r.squaredNorm();
            if (r2 >= support2) continue;
            const double f = kernel.gradient_factor(std::sqrt(r2));
            const double vr = vi.dot(r);
            const double mu = h * vr / (r2 + eta2);
            max_mu = std::max(max_mu, std::abs(mu));
            const double rho_w = boundary_rho_[w];
            const double mw = rho_w * volume;  // a boundary particle holds the volume dx^3
            double coefficient = pi_term + boundary_p_[w] / (rho_w * rho_w);
            if (vr < 0.0) coefficient -= alpha * c0 * mu / (0.5 * (rho_i + rho_w));
            Vec3 g = (coefficient * f) * r;
            if (nu > 0.0) g -= (4.0 * nu * f * r2 / ((rho_i + rho_w) * (r2 + eta2))) * vi;
            const Vec3 on_wall = (set.mass[i] * mw) * g;  // = -(force on i)
            a -= mw * g;
            moment += boundary_.x[w].cross(on_wall);
            wall_force_[i] += on_wall;
            d += mw * f * vr;
        }
        acc_[i] += a;
        drho_[i] += d;
        wall_moment_[i] += moment;
    }
    max_mu_ = max_mu;
}

void SphStep::wall_forces(const ParticleSet& set) {
    const std::size_t n = set.size();
    std::size_t touching = 0;

    // penalty contact with the tank mesh, sph.md, eq. W1 (for boundary particles the
    // backstop)
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : touching)
    for (std::size_t i = 0; i < n; ++i) {
        constexpr int max_contacts = 8;
        geometry::WallContact contacts[max_contacts];
        const int found = walls_.find_contacts(set.x[i], wall_.radius, contacts, max_contacts);
        if (found == 0) continue;
        Vec3 on_wall = Vec3::Zero(), moment = Vec3::Zero();
        for (int c = 0; c < found; ++c) {
            const geometry::WallContact& k = contacts[c];
            if (k.overlap <= 0.0) continue;
            const Vec3 f = wall_.force(k.overlap, set.v[i].dot(k.normal)) * k.normal;
            on_wall -= f;
            moment -= k.point.cross(f);
        }
        ++touching;
        acc_[i] -= on_wall / set.mass[i];
        wall_force_[i] += on_wall;
        wall_moment_[i] += moment;
    }
    wall_contacts_ = touching;

    // fixed-order sums: the same bits for any thread count
    Wrench w;
    for (std::size_t i = 0; i < n; ++i) {
        w.force += wall_force_[i];
        w.torque += wall_moment_[i];
    }
    wrench_ = w;
}

void SphStep::body_forces(const ParticleSet& set, const FrameLoads& loads, double damping_rate) {
    const std::size_t n = set.size();
    const Vec3 g = loads.gravity_tank - loads.acceleration_tank;
    const Vec3& omega = loads.angular_velocity_tank;
    const Vec3& alpha = loads.angular_acceleration_tank;
    double max_acc2 = 0.0;

    // a_rel = f/m + R^T g - a_O - alpha x r - Omega x (Omega x r) - 2 Omega x v_rel (eq. 9)
#pragma omp parallel for schedule(static) reduction(max : max_acc2)
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& r = set.x[i];
        acc_[i] += g - alpha.cross(r) - omega.cross(omega.cross(r)) -
                   2.0 * omega.cross(set.v[i]) - damping_rate * set.v[i];
        max_acc2 = std::max(max_acc2, acc_[i].squaredNorm());
    }

    // step-size control, eq. 12
    const double h = std::visit([](const auto& k) { return k.smoothing_length; }, kernel_);
    double dt = std::numeric_limits<double>::max();
    if (max_acc2 > 0.0) dt = std::min(dt, config_.courant * std::sqrt(h / std::sqrt(max_acc2)));
    dt = std::min(dt, config_.courant * h / (eos_.speed_of_sound + max_mu_));
    if (config_.kinematic_viscosity > 0.0)
        dt = std::min(dt, config_.courant * 0.125 * h * h / config_.kinematic_viscosity);
    // the penalty wall resolved by 20 steps per contact period; as the backstop behind boundary
    // particles (rarely touched) by 10, still well inside the stability limit T / pi
    dt = std::min(dt, wall_.contact_period(config_.particle_mass()) / (particles_wall_ ? 10.0 : 20.0));
    stable_dt_ = dt;
}

void SphStep::check(const ParticleSet& set, const FluidState& fluid, Stage after) const {
    const std::size_t n = set.size();
    const double rho0 = eos_.reference_density;
    const double limit = config_.max_density_deviation;
    std::size_t bad = n;
#pragma omp parallel for reduction(min : bad)
    for (std::size_t i = 0; i < n; ++i)
        if (!set.x[i].allFinite() || !set.v[i].allFinite() || !std::isfinite(fluid.density[i]) ||
            !(std::abs(fluid.density[i] / rho0 - 1.0) <= limit))
            bad = std::min(bad, i);
    if (bad == n) return;
    const Vec3& x = set.x[bad];
    const Vec3& v = set.v[bad];
    throw SimulationError(fmt::format(
        "SPH: invalid state after stage '{}' for particle {} (x = [{:.4g}, {:.4g}, {:.4g}] m, "
        "v = [{:.4g}, {:.4g}, {:.4g}] m/s, rho = {:.6g} kg/m^3, allowed rho0 (1 +- {})); raise "
        "speed_of_sound or lower courant",
        stage_name(after), set.id[bad], x.x(), x.y(), x.z(), v.x(), v.y(), v.z(),
        fluid.density[bad], limit));
}

double fluid_energy(const ParticleSet& set, const FluidState& fluid, const TaitEquation& eos) {
    const double g = eos.gamma, rho0 = eos.reference_density;
    const double scale = eos.stiffness() / rho0;
    double e = 0.0;
    for (std::size_t i = 0; i < set.size(); ++i) {
        const double ratio = fluid.density[i] / rho0;
        const double internal = scale * (std::pow(ratio, g - 1.0) / (g - 1.0) + 1.0 / ratio -
                                         g / (g - 1.0));
        e += set.mass[i] * (0.5 * set.v[i].squaredNorm() + internal);
    }
    return e;
}

}  // namespace cargodyn::sph
