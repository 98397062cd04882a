// Tangential contact shared by every normal law: a spring carrying history across steps, a
// dashpot, and the Coulomb cap |F_t| <= mu |F_n| with stick/slip (Cundall & Strack 1979;
// the LAMMPS/LIGGGHTS "tangential history" model).
#pragma once

#include "cargodyn/core/types.hpp"

#include <cmath>

namespace cargodyn::dem {

/// Advance the tangential spring `spring` [m] by one step and return the tangential force on
/// particle i [N]. `normal` is the unit contact normal (towards i), `vt` the tangential relative
/// velocity of i's contact point with respect to the partner [m/s].
inline Vec3 tangential_force(Vec3& spring, const Vec3& normal, const Vec3& vt, double kt,
                             double ct, double mu, double normal_force, double dt) {
    // keep the spring in the current tangent plane without changing its length (the contact
    // rotated since the last step)
    const double length2 = spring.squaredNorm();
    if (length2 > 0.0) {
        spring -= spring.dot(normal) * normal;
        const double projected2 = spring.squaredNorm();
        if (projected2 > 0.0) spring *= std::sqrt(length2 / projected2);
    }
    spring += vt * dt;
    Vec3 ft = -kt * spring - ct * vt;

    // Coulomb: slip when the trial force exceeds the cap; the spring then carries exactly the
    // capped force (no stored excess)
    const double cap = mu * std::abs(normal_force);
    const double ft2 = ft.squaredNorm();
    if (ft2 > cap * cap) {
        ft *= cap / std::sqrt(ft2);
        spring = kt > 0.0 ? Vec3(-ft / kt) : Vec3::Zero();
    }
    return ft;
}

/// Rolling resistance torque on i (constant-torque model, Ai et al. 2011 model A), limited so
/// that it cannot reverse the relative spin within one step.
inline Vec3 rolling_torque(const Vec3& relative_spin, double mu_roll, double effective_radius,
                           double normal_force, double effective_inertia, double dt) {
    const double spin = relative_spin.norm();
    if (mu_roll <= 0.0 || spin <= 0.0) return Vec3::Zero();
    const double limit = effective_inertia * spin / dt;
    const double torque = std::min(mu_roll * effective_radius * std::abs(normal_force), limit);
    return -torque / spin * relative_spin;
}

}  // namespace cargodyn::dem
