// Wendland C2 kernel in three dimensions with support 2h (Wendland 1995, Adv. Comput. Math. 4:389;
// normalisation as in Dehnen & Aly 2012, MNRAS 425:1068, table 1, and DualSPHysics, CPC 187
// (2015) 204, eq. 5). Reference: docs/models/sph.md, section "Kernels".
#pragma once

#include "cargodyn/core/types.hpp"

#include <numbers>
#include <string_view>

namespace cargodyn::sph {

/// W(r) = 21 / (16 pi h^3) (1 - q/2)^4 (2 q + 1), q = r / h, for q <= 2; zero beyond.
struct WendlandC2 {
    static constexpr std::string_view keyword = "wendland_c2";

    double smoothing_length;  ///< h [m]
    double support_radius;    ///< 2 h: W and its gradient vanish at and beyond it [m]
    double sigma;             ///< 21 / (16 pi h^3) [1/m^3]

    explicit WendlandC2(double h)
        : smoothing_length(h),
          support_radius(2.0 * h),
          sigma(21.0 / (16.0 * std::numbers::pi * h * h * h)) {}

    /// Kernel value at distance r [m] from the centre [1/m^3].
    double value(double r) const {
        const double q = r / smoothing_length;
        if (q >= 2.0) return 0.0;
        const double a = 1.0 - 0.5 * q;
        return sigma * a * a * a * a * (2.0 * q + 1.0);
    }

    /// dW/dr at distance r [1/m^4].
    double derivative(double r) const {
        const double q = r / smoothing_length;
        if (q >= 2.0) return 0.0;
        const double a = 1.0 - 0.5 * q;
        return -5.0 * sigma * q * a * a * a / smoothing_length;
    }

    /// (1/r) dW/dr, so that the gradient is gradient_factor(|r|) r; finite at r = 0 [1/m^5].
    double gradient_factor(double r) const {
        const double q = r / smoothing_length;
        if (q >= 2.0) return 0.0;
        const double a = 1.0 - 0.5 * q;
        return -5.0 * sigma * a * a * a / (smoothing_length * smoothing_length);
    }

    /// Gradient with respect to the centre offset r = x - x_centre [1/m^4].
    Vec3 gradient(const Vec3& r) const { return gradient_factor(r.norm()) * r; }
};

}  // namespace cargodyn::sph
