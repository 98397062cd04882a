// Similarity tyre (Pacejka & Sharp 1991; Pacejka, Tire and Vehicle Dynamics, sec. 4.3.2, 7.2).

#include "cargodyn/vehicle/similarity_tyre.hpp"

#include <cmath>
#include <numbers>
#include "cargodyn/core/error.hpp"

namespace cargodyn::vehicle {

namespace {

/// Magic Formula y = D sin(C atan(Bx - E(Bx - atan Bx))).
double magic_formula(double x, double b, double c, double d, double e) {
    const double bx = b * x;
    return d * std::sin(c * std::atan(bx - e * (bx - std::atan(bx))));
}

/// Slip at the peak of the Magic Formula: the argument of sin reaches pi/2 (needs 1 < C < 2).
double peak_slip(double b, double c, double e) {
    const double target = std::tan(0.5 * std::numbers::pi / c);
    double lo = 0.0, hi = 1.0;
    const auto phi = [&](double x) { return b * x - e * (b * x - std::atan(b * x)); };
    while (phi(hi) < target) hi *= 2.0;
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        (phi(mid) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

/// Weight of the low-speed damping: 1 at standstill, 0 from the threshold speed on.
double low_speed_weight(double speed, double threshold) {
    if (speed >= threshold) return 0.0;
    return 0.5 * (1.0 + std::cos(std::numbers::pi * speed / threshold));
}

/// Relaxation ODE d(rho)/dt = -v_slip - (|V|/sigma) rho, integrated exactly over dt.
double relax(double deflection, double slip_velocity, double speed, double length, double dt) {
    const double rate = std::abs(speed) / length;
    if (rate * dt < 1e-9) return deflection - slip_velocity * dt;
    const double decay = std::exp(-rate * dt);
    return deflection * decay - slip_velocity * (1.0 - decay) / rate;
}

}  // namespace

SimilarityTyre::SimilarityTyre(const Parameters& p) : p_(p) {
    if (!(p.longitudinal_shape > 1.0 && p.longitudinal_shape < 2.0) ||
        !(p.lateral_shape > 1.0 && p.lateral_shape < 2.0))
        throw ScenarioError("similarity tyre: Magic Formula shape factors C must lie in (1, 2)");
    if (!(p.longitudinal_curvature < 1.0) || !(p.lateral_curvature < 1.0))
        throw ScenarioError("similarity tyre: Magic Formula curvature factors E must be < 1");
    const double d0 = p.reference_friction * p.reference_load;
    bx_ = p.longitudinal_stiffness / (p.longitudinal_shape * d0);
    by_ = p.cornering_stiffness / (p.lateral_shape * d0);
    peak_slip_ratio_ = peak_slip(bx_, p.longitudinal_shape, p.longitudinal_curvature);
    peak_slip_angle_ = peak_slip(by_, p.lateral_shape, p.lateral_curvature);
}

double SimilarityTyre::reference_longitudinal_force(double kappa) const {
    return magic_formula(kappa, bx_, p_.longitudinal_shape, p_.reference_friction * p_.reference_load,
                         p_.longitudinal_curvature);
}

double SimilarityTyre::reference_lateral_force(double alpha) const {
    return magic_formula(alpha, by_, p_.lateral_shape, p_.reference_friction * p_.reference_load,
                         p_.lateral_curvature);
}

double SimilarityTyre::cornering_stiffness(double fz) const {
    return p_.cornering_stiffness *
           std::pow(std::max(fz, 0.0) / p_.reference_load, p_.cornering_stiffness_exponent);
}

double SimilarityTyre::longitudinal_stiffness(double fz) const {
    return p_.longitudinal_stiffness * std::max(fz, 0.0) / p_.reference_load;
}

TyreForces SimilarityTyre::steady_forces(double kappa, double alpha, double fz, double mu) const {
    TyreForces f;
    f.slip_ratio = kappa;
    f.slip_angle = alpha;
    if (!(fz > 0.0) || !(mu > 0.0)) return f;

    // eq. (1): force scale of the similarity method
    const double scale = mu * fz / (p_.reference_friction * p_.reference_load);

    // eq. (2): equivalent slips on the reference curves, normalised by their peak slips
    const double lambda_x = longitudinal_stiffness(fz) / p_.longitudinal_stiffness / scale;
    const double lambda_y = cornering_stiffness(fz) / p_.cornering_stiffness / scale;
    const double sx = lambda_x * kappa / peak_slip_ratio_;
    const double sy = lambda_y * alpha / peak_slip_angle_;
    const double s = std::hypot(sx, sy);

    // eq. (3): combined forces share one normalised slip, each along its slip direction
    if (s < 1e-12) {
        f.longitudinal = longitudinal_stiffness(fz) * kappa;
        f.lateral = cornering_stiffness(fz) * alpha;
    } else {
        f.longitudinal = scale * (sx / s) * reference_longitudinal_force(s * peak_slip_ratio_);
        f.lateral = scale * (sy / s) * reference_lateral_force(s * peak_slip_angle_);
    }

    // eq. (4): aligning moment from a pneumatic trail that vanishes as the tyre saturates
    f.aligning_moment = -p_.pneumatic_trail / (1.0 + s * s) * f.lateral;
    return f;
}

TyreForces SimilarityTyre::forces(const ContactKinematics& k, double fz) const {
    const double kappa = deflection_x_ / p_.longitudinal_relaxation_length;
    const double alpha = std::atan(deflection_y_ / p_.lateral_relaxation_length);
    TyreForces f = steady_forces(kappa, alpha, fz, k.friction);
    if (!(fz > 0.0)) return f;

    // low-speed damping of the slip velocities (Pacejka sec. 8.6), fading out with speed
    const double w = low_speed_weight(std::abs(k.longitudinal_velocity), p_.low_speed_threshold) *
                     std::min(1.0, fz / p_.reference_load) * p_.low_speed_damping;
    f.longitudinal -= w * (k.longitudinal_velocity - k.rolling_velocity);
    f.lateral -= w * k.lateral_velocity;

    // the resultant never exceeds the friction limit mu F_z
    const double limit = k.friction * fz;
    const double magnitude = std::hypot(f.longitudinal, f.lateral);
    if (magnitude > limit) {
        f.longitudinal *= limit / magnitude;
        f.lateral *= limit / magnitude;
    }
    return f;
}

void SimilarityTyre::advance(const ContactKinematics& k, double dt) {
    const double slip_x = k.longitudinal_velocity - k.rolling_velocity;
    deflection_x_ = relax(deflection_x_, slip_x, k.longitudinal_velocity,
                          p_.longitudinal_relaxation_length, dt);
    deflection_y_ = relax(deflection_y_, k.lateral_velocity, k.longitudinal_velocity,
                          p_.lateral_relaxation_length, dt);
}

void SimilarityTyre::reset(const ContactKinematics& k) {
    const double speed = std::abs(k.longitudinal_velocity);
    if (speed < 1e-6) {
        deflection_x_ = deflection_y_ = 0.0;
        return;
    }
    deflection_x_ = -p_.longitudinal_relaxation_length *
                    (k.longitudinal_velocity - k.rolling_velocity) / speed;
    deflection_y_ = -p_.lateral_relaxation_length * k.lateral_velocity / speed;
}

std::unique_ptr<TyreModel> SimilarityTyre::clone() const {
    return std::make_unique<SimilarityTyre>(*this);
}

}  // namespace cargodyn::vehicle
