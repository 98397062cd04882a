// Cubic B-spline kernel in three dimensions with support 2h (Monaghan & Lattanzio 1985, A&A
// 149:135, eq. 21; Monaghan 1992, ARA&A 30:543). Reference: docs/models/sph.md, "Kernels".
#pragma once

#include "cargodyn/core/types.hpp"

#include <numbers>
#include <string_view>

namespace cargodyn::sph {

/// W(r) = 1 / (pi h^3) [1 - 1.5 q^2 + 0.75 q^3] for q < 1, 1 / (pi h^3) 0.25 (2 - q)^3 for
/// 1 <= q < 2, zero beyond; q = r / h.
struct CubicSpline {
    static constexpr std::string_view keyword = "cubic_spline";

    double smoothing_length;  ///< h [m]
    double support_radius;    ///< 2 h: W and its gradient vanish at and beyond it [m]
    double sigma;             ///< 1 / (pi h^3) [1/m^3]

    explicit CubicSpline(double h)
        : smoothing_length(h),
          support_radius(2.0 * h),
          sigma(1.0 / (std::numbers::pi * h * h * h)) {}

    /// Kernel value at distance r [m] from the centre [1/m^3].
    double value(double r) const {
        const double q = r / smoothing_length;
        if (q >= 2.0) return 0.0;
        if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        const double a = 2.0 - q;
        return sigma * 0.25 * a * a * a;
    }

    /// dW/dr at distance r [1/m^4].
    double derivative(double r) const {
        const double q = r / smoothing_length;
        if (q >= 2.0) return 0.0;
        if (q < 1.0) return sigma * (-3.0 * q + 2.25 * q * q) / smoothing_length;
        const double a = 2.0 - q;
        return -0.75 * sigma * a * a / smoothing_length;
    }

    /// (1/r) dW/dr, so that the gradient is gradient_factor(|r|) r; finite at r = 0 [1/m^5].
    double gradient_factor(double r) const {
        const double h = smoothing_length;
        const double q = r / h;
        if (q >= 2.0) return 0.0;
        if (q < 1.0) return sigma * (-3.0 + 2.25 * q) / (h * h);
        const double a = 2.0 - q;
        return -0.75 * sigma * a * a / (h * h * q);
    }

    /// Gradient with respect to the centre offset r = x - x_centre [1/m^4].
    Vec3 gradient(const Vec3& r) const { return gradient_factor(r.norm()) * r; }
};

}  // namespace cargodyn::sph
