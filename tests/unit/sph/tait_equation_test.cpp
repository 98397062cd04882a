// Tait equation of state: zero pressure at rho0, the inverse, and the sound speed it encodes.
// Reference: Monaghan 1994, eq. 3.6; c^2 = dp/drho = c0^2 at rho0 (B = c0^2 rho0 / gamma).
// Tolerances: 1e-12 relative (round-off); the derivative by central differences to 1e-6.
#include "cargodyn/sph/tait_equation.hpp"

#include <gtest/gtest.h>

namespace cargodyn::sph {
namespace {

TEST(TaitEquation, InverseAndSoundSpeed) {
    constexpr double tolerance = 1e-12;
    for (double gamma : {7.0, 1.0, 3.5}) {
        const TaitEquation eos{1000.0, 20.0, gamma};
        EXPECT_EQ(eos.pressure(1000.0), 0.0);
        for (double p : {-1000.0, 0.0, 500.0, 2e4})
            EXPECT_NEAR(eos.pressure(eos.density(p)), p, tolerance * (std::abs(p) + eos.stiffness()));
        const double d = 1e-3;
        const double c2 = (eos.pressure(1000.0 + d) - eos.pressure(1000.0 - d)) / (2 * d);
        EXPECT_NEAR(c2, 400.0, 1e-6 * 400.0) << "gamma " << gamma;
    }
}

}  // namespace
}  // namespace cargodyn::sph
