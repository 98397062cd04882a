// Variable-projection fit of sloshing modes to a wall-force record (see modal_fit.hpp).
//
// Design note: each mode's response is computed by the exact discretisation of its oscillator
// for an acceleration linear between samples (the matrix exponential of the oscillator augmented
// by a and da/dt), so any dt needs no sub-steps and a noise-free fit is limited by round-off
// alone. RK4 with sub-steps (omega dt <= 0.05) was the alternative: slower, and its error would
// bias the fitted frequencies. The masses enter linearly and are eliminated by least squares
// (variable projection), which leaves two nonlinear parameters per mode: log omega and a logistic
// transform of zeta that keeps it in (0, 0.5).
#include "cargodyn/cargo/modal_fit.hpp"

#include "cargodyn/core/error.hpp"

#include <Eigen/Dense>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

namespace cargodyn::cargo {

namespace {

constexpr double max_damping_ratio = 0.5;
constexpr double initial_damping_ratio = 0.02;   // where the scan starts; its log grid refines it
constexpr double scan_range = 0.3;               // scanned: +-30 % of the initial frequency
constexpr int scan_points = 61;                  // 1 % of the initial frequency apart
constexpr int scan_passes = 2;                   // the second sees the other modes near their best
constexpr int fine_points = 10;                  // per coarse step on either side
constexpr double scan_min_damping_ratio = 1e-3;  // then up by factors of 1.5
constexpr double derivative_step = 1e-6;         // in log omega and the zeta transform
constexpr int max_iterations = 200;
constexpr double roundoff_cost = 1e-26;  // relative misfit 1e-13: the record is matched
constexpr double min_separation = 0.01;  // two modes closer than 1 % are one mode

struct Oscillator {
    double omega;  ///< [rad/s]
    double zeta;   ///< [-]
};

Oscillator oscillator_of(const Eigen::VectorXd& theta, std::size_t n) {
    return {std::exp(theta[2 * n]), max_damping_ratio / (1.0 + std::exp(-theta[2 * n + 1]))};
}

double damping_parameter(double zeta) { return -std::log(max_damping_ratio / zeta - 1.0); }

/// exp(m) by scaling and squaring: below norm 0.5, 18 Taylor terms reach round-off.
Eigen::Matrix4d exponential(const Eigen::Matrix4d& m) {
    const double norm = m.cwiseAbs().rowwise().sum().maxCoeff();
    const int squarings = norm > 0.5 ? static_cast<int>(std::ceil(std::log2(norm / 0.5))) : 0;
    const Eigen::Matrix4d scaled = m / std::ldexp(1.0, squarings);
    Eigen::Matrix4d sum = Eigen::Matrix4d::Identity();
    Eigen::Matrix4d term = Eigen::Matrix4d::Identity();
    for (int k = 1; k <= 18; ++k) {
        term = term * scaled / k;
        sum += term;
    }
    for (int s = 0; s < squarings; ++s) sum = sum * sum;
    return sum;
}

/// Response of one mode, sample by sample: (q, q') at sample k+1 is phi (q, q')_k + hold a_k +
/// ramp (a_{k+1} - a_k), exact for a linear between samples. The state (q, q', a, da/dt) obeys
/// z' = M z; the columns of exp(M dt) for a and da/dt give hold and ramp.
void simulate_mode(std::span<const ModalRecord> records, const Oscillator& o,
                   Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> q_ddot) {
    Eigen::Index row = 0;
    for (const ModalRecord& record : records) {
        Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
        m(0, 1) = 1.0;
        m(1, 0) = -o.omega * o.omega;
        m(1, 1) = -2.0 * o.zeta * o.omega;
        m(1, 2) = -1.0;
        m(2, 3) = 1.0;
        const Eigen::Matrix4d e = exponential(m * record.dt);
        const Eigen::Matrix2d phi = e.topLeftCorner<2, 2>();
        const Eigen::Vector2d hold = e.block<2, 1>(0, 2);
        const Eigen::Vector2d ramp = e.block<2, 1>(0, 3) / record.dt;

        // from rest at the first sample (modal_fit.hpp)
        Eigen::Vector2d x = Eigen::Vector2d::Zero();
        const std::vector<double>& a = record.acceleration;
        for (std::size_t k = 0; k < a.size(); ++k, ++row) {
            q[row] = x[0];
            q_ddot[row] = -a[k] - 2.0 * o.zeta * o.omega * x[1] - o.omega * o.omega * x[0];
            if (k + 1 < a.size()) x = phi * x + hold * a[k] + ramp * (a[k + 1] - a[k]);
        }
    }
}

/// The force fit for fixed oscillators: one column -q_n'' per mode, all records one after the
/// other; the masses are the least-squares solution and the residual is what they leave.
/// Nothing the size of a record is allocated per evaluation: a fit evaluates it some hundred
/// times, and fresh pages for each would cost more than the arithmetic (measured, 10^4 samples).
class ForceFit {
  public:
    ForceFit(std::span<const ModalRecord> records, std::size_t modes) : records_(records) {
        Eigen::Index samples = 0;
        for (const ModalRecord& r : records) samples += static_cast<Eigen::Index>(r.force.size());
        force_.resize(samples);
        Eigen::Index row = 0;
        for (const ModalRecord& r : records)
            for (double f : r.force) force_[row++] = f;
        force_norm_ = force_.norm();
        columns_.setZero(samples, static_cast<Eigen::Index>(modes));
        scratch_.resize(samples);
    }

    Eigen::Index samples() const { return force_.size(); }

    void set_mode(std::size_t n, const Oscillator& o) {
        auto column = columns_.col(static_cast<Eigen::Index>(n));
        simulate_mode(records_, o, scratch_, column);
        column = -column;
    }

    /// Least-squares masses [kg] by the normal equations: well conditioned for a few modes of
    /// distinct frequencies, and LDLT stays finite when the scan makes one column repeat another.
    Eigen::VectorXd masses() const {
        const Eigen::MatrixXd gram = columns_.transpose() * columns_;
        return gram.ldlt().solve(columns_.transpose() * force_);
    }

    /// Least-squares masses [kg] by a rank-revealing QR, for the reported result.
    Eigen::VectorXd accurate_masses() const { return columns_.colPivHouseholderQr().solve(force_); }

    /// (force - model) / |force|, so that its squared norm is the relative misfit.
    void compute_residual(Eigen::Ref<Eigen::VectorXd> out) const {
        out = force_;
        out.noalias() -= columns_ * masses();
        out /= force_norm_;
    }

    double cost() {
        compute_residual(scratch_);
        return scratch_.squaredNorm();
    }

  private:
    std::span<const ModalRecord> records_;
    Eigen::VectorXd force_;
    double force_norm_ = 0.0;
    Eigen::MatrixXd columns_;
    Eigen::VectorXd scratch_;
};

void check_record(const ModalRecord& r, std::size_t index) {
    const std::size_t n = r.acceleration.size();
    if (!(r.dt > 0.0) || !std::isfinite(r.dt))
        throw SimulationError(
            fmt::format("modal fit: record {} has dt = {} s, expected > 0", index, r.dt));
    if (n < 2)
        throw SimulationError(fmt::format(
            "modal fit: record {} has {} acceleration samples, expected at least 2", index, n));
    if (r.force.size() != n)
        throw SimulationError(
            fmt::format("modal fit: record {} has {} force samples, expected {} "
                        "(one per acceleration sample)",
                        index, r.force.size(), n));
    if (!r.moment.empty() && r.moment.size() != n)
        throw SimulationError(
            fmt::format("modal fit: record {} has {} moment samples, expected {} "
                        "or none",
                        index, r.moment.size(), n));
    if (!(r.gravity > 0.0) || !std::isfinite(r.gravity))
        throw SimulationError(fmt::format("modal fit: record {} has gravity {} m/s^2, expected > 0",
                                          index, r.gravity));
    const auto finite = [](const std::vector<double>& v) {
        return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    if (!finite(r.acceleration) || !finite(r.force) || !finite(r.moment))
        throw SimulationError(fmt::format("modal fit: record {} has a non-finite sample", index));
}

void check_input(std::span<const ModalRecord> records, std::span<const double> initial) {
    if (records.empty()) throw SimulationError("modal fit: no record given");
    if (initial.empty()) throw SimulationError("modal fit: no initial frequency given");
    std::size_t samples = 0;
    double force_square = 0.0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        check_record(records[i], i);
        samples += records[i].force.size();
        for (double f : records[i].force) force_square += f * f;
    }
    if (samples <= 3 * initial.size())
        throw SimulationError(
            fmt::format("modal fit: {} samples for {} modes, expected more than {}", samples,
                        initial.size(), 3 * initial.size()));
    if (force_square == 0.0)
        throw SimulationError("modal fit: the force is zero in every record (nothing to fit)");
    for (std::size_t n = 0; n < initial.size(); ++n) {
        if (!(initial[n] > 0.0) || !std::isfinite(initial[n]))
            throw SimulationError(fmt::format(
                "modal fit: initial frequency {} is {} rad/s, expected > 0", n, initial[n]));

        // the scan must stay below the Nyquist frequency of every record
        for (std::size_t i = 0; i < records.size(); ++i)
            if ((1.0 + scan_range) * initial[n] * records[i].dt >= std::numbers::pi)
                throw SimulationError(fmt::format(
                    "modal fit: mode {} ({} rad/s, scanned to +{:.0f} %) is above the Nyquist "
                    "frequency {} rad/s of record {}",
                    n, initial[n], 100.0 * scan_range, std::numbers::pi / records[i].dt, i));
    }
}

/// Coarse scan against a wrong basin, one mode at a time with the others held: the frequency on
/// a 1 % grid over +-30 % of its initial value, then on a 0.1 % grid about the best point (a
/// long record's basin is a few per cent wide), then the damping ratio on a log grid.
void scan_modes(ForceFit& fit, std::vector<Oscillator>& modes, std::span<const double> initial) {
    for (int pass = 0; pass < scan_passes; ++pass)
        for (std::size_t n = 0; n < modes.size(); ++n) {
            Oscillator best = modes[n];
            double best_cost = std::numeric_limits<double>::infinity();
            const auto try_mode = [&](const Oscillator& o) {
                fit.set_mode(n, o);
                const double c = fit.cost();
                if (c < best_cost) {
                    best_cost = c;
                    best = o;
                }
            };
            const double coarse_step = 2.0 * scan_range * initial[n] / (scan_points - 1);
            for (int i = 0; i < scan_points; ++i)
                try_mode({initial[n] * (1.0 - scan_range) + i * coarse_step, modes[n].zeta});
            const Oscillator coarse = best;
            for (int i = -fine_points; i <= fine_points; ++i)
                try_mode({coarse.omega + i * coarse_step / fine_points, coarse.zeta});
            const double omega = best.omega;
            for (double zeta = scan_min_damping_ratio; zeta < max_damping_ratio; zeta *= 1.5)
                try_mode({omega, zeta});
            modes[n] = best;
            fit.set_mode(n, best);
        }
}

/// Jacobian of the variable-projection residual by central differences into `j`; mode n's
/// parameters move only mode n's column, so each difference re-simulates one mode.
void compute_jacobian(ForceFit& fit, const Eigen::VectorXd& theta, Eigen::MatrixXd& j,
                      Eigen::VectorXd& minus) {
    for (Eigen::Index p = 0; p < theta.size(); ++p) {
        const auto n = static_cast<std::size_t>(p / 2);
        Eigen::VectorXd shifted = theta;
        shifted[p] = theta[p] + derivative_step;
        fit.set_mode(n, oscillator_of(shifted, n));
        fit.compute_residual(j.col(p));
        shifted[p] = theta[p] - derivative_step;
        fit.set_mode(n, oscillator_of(shifted, n));
        fit.compute_residual(minus);
        j.col(p) = (j.col(p) - minus) / (2.0 * derivative_step);
        fit.set_mode(n, oscillator_of(theta, n));
    }
}

void set_modes(ForceFit& fit, const Eigen::VectorXd& theta) {
    for (std::size_t n = 0; 2 * n < static_cast<std::size_t>(theta.size()); ++n)
        fit.set_mode(n, oscillator_of(theta, n));
}

/// Levenberg-Marquardt (Marquardt 1963, SIAM J. Appl. Math. 11:431) with diagonal scaling.
/// Converged when the misfit is at round-off, when a step changes the parameters by < 1e-10 or
/// the misfit by < 1e-13 of itself, or when no step, however short, lowers the misfit.
/// Leaves `fit` at the returned parameters.
Eigen::VectorXd refine(ForceFit& fit, Eigen::VectorXd theta) {
    Eigen::VectorXd r(fit.samples());
    Eigen::VectorXd trial_r(fit.samples());
    Eigen::MatrixXd j(fit.samples(), theta.size());
    fit.compute_residual(r);
    double cost = r.squaredNorm();
    double lambda = 1e-3;
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
        if (cost < roundoff_cost) return theta;
        compute_jacobian(fit, theta, j, trial_r);
        const Eigen::VectorXd gradient = j.transpose() * r;
        const Eigen::MatrixXd normal = j.transpose() * j;
        const Eigen::VectorXd scale =
            normal.diagonal().cwiseMax(1e-15 * normal.diagonal().maxCoeff() + 1e-300);
        while (true) {
            Eigen::MatrixXd damped = normal;
            damped.diagonal() += lambda * scale;
            const Eigen::VectorXd step = damped.ldlt().solve(-gradient);
            const Eigen::VectorXd trial = theta + step;
            set_modes(fit, trial);
            fit.compute_residual(trial_r);
            const double trial_cost = trial_r.squaredNorm();
            if (std::isfinite(trial_cost) && trial_cost < cost) {
                const bool converged =
                    step.lpNorm<Eigen::Infinity>() < 1e-10 || cost - trial_cost < 1e-13 * cost;
                theta = trial;
                cost = trial_cost;
                r.swap(trial_r);
                lambda = std::max(lambda / 3.0, 1e-12);
                if (converged) return theta;
                break;
            }
            lambda *= 4.0;
            if (lambda > 1e16) {  // no step, however short, lowers the misfit: a minimum
                set_modes(fit, theta);
                return theta;
            }
        }
    }
    throw SimulationError(fmt::format(
        "modal fit: Levenberg-Marquardt did not converge in {} iterations (relative misfit {})",
        max_iterations, std::sqrt(cost)));
}

/// Stop loudly on masses the model cannot have and on modes that are one mode twice.
void check_modes(const std::vector<FittedMode>& modes) {
    for (std::size_t n = 0; n < modes.size(); ++n) {
        if (!std::isfinite(modes[n].mass) || !std::isfinite(modes[n].frequency))
            throw SimulationError(
                fmt::format("modal fit: mode {} is not finite (omega {} rad/s, "
                            "mass {} kg)",
                            n, modes[n].frequency, modes[n].mass));
        if (modes[n].mass < 0.0)
            throw SimulationError(fmt::format(
                "modal fit: mode {} ({:.4g} rad/s) has a negative mass {:.4g} kg (too many modes "
                "for the record, or the record does not excite this one)",
                n, modes[n].frequency, modes[n].mass));
        for (std::size_t k = 0; k < n; ++k)
            if (std::abs(modes[n].frequency - modes[k].frequency) <
                min_separation * std::max(modes[n].frequency, modes[k].frequency))
                throw SimulationError(fmt::format(
                    "modal fit: modes {} and {} converged to the same frequency ({:.4g} and "
                    "{:.4g} rad/s); give initial frequencies further apart or fewer modes",
                    k, n, modes[k].frequency, modes[n].frequency));
    }
}

/// Heights [m] by least squares of (moment - sum m_n g q_n) on the columns -m_n q_n'', over the
/// records that have a moment; NaN heights and residual when none has.
void fit_heights(std::span<const ModalRecord> records, ModalFit& result) {
    const auto modes = static_cast<Eigen::Index>(result.modes.size());
    Eigen::Index rows = 0;
    Eigen::Index moment_rows = 0;
    for (const ModalRecord& r : records) {
        rows += static_cast<Eigen::Index>(r.force.size());
        moment_rows += static_cast<Eigen::Index>(r.moment.size());
    }
    result.moment_residual = std::numeric_limits<double>::quiet_NaN();
    if (moment_rows == 0) return;

    Eigen::MatrixXd q(rows, modes);
    Eigen::MatrixXd q_ddot(rows, modes);
    for (Eigen::Index n = 0; n < modes; ++n) {
        const FittedMode& mode = result.modes[static_cast<std::size_t>(n)];
        simulate_mode(records, {mode.frequency, mode.damping_ratio}, q.col(n), q_ddot.col(n));
    }

    // the rows of the records with a moment; the spring term m g q is known once m is
    Eigen::MatrixXd columns(moment_rows, modes);
    Eigen::VectorXd target(moment_rows);
    Eigen::Index row = 0;
    Eigen::Index out = 0;
    double moment_square = 0.0;
    for (const ModalRecord& r : records) {
        for (std::size_t k = 0; k < r.moment.size(); ++k, ++out) {
            target[out] = r.moment[k];
            moment_square += r.moment[k] * r.moment[k];
            for (Eigen::Index n = 0; n < modes; ++n) {
                const double m = result.modes[static_cast<std::size_t>(n)].mass;
                columns(out, n) = -m * q_ddot(row + static_cast<Eigen::Index>(k), n);
                target[out] -= m * r.gravity * q(row + static_cast<Eigen::Index>(k), n);
            }
        }
        row += static_cast<Eigen::Index>(r.force.size());
    }
    if (moment_square == 0.0)
        throw SimulationError("modal fit: the moment is zero in every record that has one");

    const Eigen::VectorXd heights = columns.colPivHouseholderQr().solve(target);
    for (Eigen::Index n = 0; n < modes; ++n)
        result.modes[static_cast<std::size_t>(n)].height = heights[n];
    result.moment_residual = (target - columns * heights).norm() / std::sqrt(moment_square);
}

}  // namespace

ModalFit fit_modes(std::span<const ModalRecord> records,
                   std::span<const double> initial_frequencies) {
    check_input(records, initial_frequencies);
    const std::size_t mode_count = initial_frequencies.size();

    // coarse scan from the initial frequencies, then all modes refined together
    ForceFit fit(records, mode_count);
    std::vector<Oscillator> modes;
    for (std::size_t n = 0; n < mode_count; ++n) {
        modes.push_back({initial_frequencies[n], initial_damping_ratio});
        fit.set_mode(n, modes[n]);
    }
    scan_modes(fit, modes, initial_frequencies);
    Eigen::VectorXd theta(2 * mode_count);
    for (std::size_t n = 0; n < mode_count; ++n) {
        theta[2 * n] = std::log(modes[n].omega);
        theta[2 * n + 1] = damping_parameter(modes[n].zeta);
    }
    theta = refine(fit, theta);

    // masses from the force, then the heights from the moment with the same responses
    const Eigen::VectorXd masses = fit.accurate_masses();
    ModalFit result;
    result.force_residual = std::sqrt(fit.cost());
    for (std::size_t n = 0; n < mode_count; ++n) {
        const Oscillator o = oscillator_of(theta, n);
        result.modes.push_back({o.omega, o.zeta, masses[static_cast<Eigen::Index>(n)],
                                std::numeric_limits<double>::quiet_NaN()});
    }
    check_modes(result.modes);
    fit_heights(records, result);
    return result;
}

}  // namespace cargodyn::cargo
