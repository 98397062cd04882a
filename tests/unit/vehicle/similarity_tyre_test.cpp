// Similarity tyre: pure-slip curves equal the Magic Formula, load and friction scaling, combined
// slip, relaxation. Reference: docs/models/similarity_tyre.md eq. (1)-(5).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cargodyn/vehicle/similarity_tyre.hpp"

namespace cargodyn::vehicle {
namespace {

SimilarityTyre::Parameters truck_front_tyre() {
    SimilarityTyre::Parameters p;  // the defaults are the front tyre of models/truck_18t.toml
    return p;
}

double magic_formula(double x, double b, double c, double d, double e) {
    return d * std::sin(c * std::atan(b * x - e * (b * x - std::atan(b * x))));
}

// Reference: at F_z = F_z0 and mu = mu_0 the pure-slip forces are the Magic Formula with
// D = mu_0 F_z0, B = C_F / (C D). Tolerance: 1e-9 relative (same formula, rounding only).
TEST(SimilarityTyre, PureSlipAtReferenceLoadEqualsMagicFormula) {
    constexpr double tolerance = 1e-9;
    const SimilarityTyre::Parameters p = truck_front_tyre();
    const SimilarityTyre tyre(p);
    const double d = p.reference_friction * p.reference_load;
    const double bx = p.longitudinal_stiffness / (p.longitudinal_shape * d);
    const double by = p.cornering_stiffness / (p.lateral_shape * d);
    for (double kappa : {-1.0, -0.3, -0.1, -0.02, 0.01, 0.05, 0.15, 0.5}) {
        const double expected = magic_formula(kappa, bx, p.longitudinal_shape, d, p.longitudinal_curvature);
        const TyreForces f = tyre.steady_forces(kappa, 0.0, p.reference_load, p.reference_friction);
        EXPECT_NEAR(f.longitudinal, expected, tolerance * d) << "kappa " << kappa;
        EXPECT_NEAR(f.lateral, 0.0, tolerance * d);
    }
    for (double alpha : {-0.4, -0.1, -0.01, 0.02, 0.08, 0.2, 0.6}) {
        const double expected = magic_formula(alpha, by, p.lateral_shape, d, p.lateral_curvature);
        const TyreForces f = tyre.steady_forces(0.0, alpha, p.reference_load, p.reference_friction);
        EXPECT_NEAR(f.lateral, expected, tolerance * d) << "alpha " << alpha;
        EXPECT_NEAR(f.longitudinal, 0.0, tolerance * d);
    }
}

// Reference: similarity scaling, eq. (1)-(2): F(F_z, mu) = (mu F_z / mu_0 F_z0) F_0(slip_eq),
// so the peak scales with mu F_z, and the slope at zero slip is C_Falpha(F_z) =
// C_Falpha0 (F_z/F_z0)^q independent of mu. Tolerance: 1e-3 (peak found on a 1e-4 grid;
// slope by a 1e-6 rad difference quotient).
TEST(SimilarityTyre, LoadAndFrictionScaling) {
    constexpr double tolerance = 1e-3;
    const SimilarityTyre::Parameters p = truck_front_tyre();
    const SimilarityTyre tyre(p);
    for (double load : {0.5 * p.reference_load, p.reference_load, 1.6 * p.reference_load}) {
        for (double mu : {0.3, 0.8, 1.0}) {
            double peak_x = 0.0, peak_y = 0.0;
            for (double s = 1e-4; s < 1.0; s += 1e-4) {
                peak_x = std::max(peak_x, tyre.steady_forces(s, 0.0, load, mu).longitudinal);
                peak_y = std::max(peak_y, tyre.steady_forces(0.0, s, load, mu).lateral);
            }
            EXPECT_NEAR(peak_x / (mu * load), 1.0, tolerance) << load << " N, mu " << mu;
            EXPECT_NEAR(peak_y / (mu * load), 1.0, tolerance) << load << " N, mu " << mu;
            const double h = 1e-6;
            const double slope = tyre.steady_forces(0.0, h, load, mu).lateral / h;
            const double expected = p.cornering_stiffness *
                                    std::pow(load / p.reference_load, p.cornering_stiffness_exponent);
            EXPECT_NEAR(slope / expected, 1.0, tolerance);
            const double slope_x = tyre.steady_forces(h, 0.0, load, mu).longitudinal / h;
            EXPECT_NEAR(slope_x / (p.longitudinal_stiffness * load / p.reference_load), 1.0, tolerance);
        }
    }
}

// Reference: combined slip through one normalised slip, eq. (3): |F| <= mu F_z always, and
// adding slip in the other direction never increases a component (F_0(s)/s is non-increasing).
// Tolerance: 1e-9 relative (inequalities, rounding only).
TEST(SimilarityTyre, CombinedSlipStaysInsideFrictionCircleAndReducesEachComponent) {
    constexpr double tolerance = 1e-9;
    const SimilarityTyre::Parameters p = truck_front_tyre();
    const SimilarityTyre tyre(p);
    const double load = 42000.0, mu = 0.7;
    for (double kappa = -1.0; kappa <= 1.0; kappa += 0.05) {
        for (double alpha = -0.5; alpha <= 0.5; alpha += 0.025) {
            const TyreForces f = tyre.steady_forces(kappa, alpha, load, mu);
            EXPECT_LE(std::hypot(f.longitudinal, f.lateral), mu * load * (1 + tolerance));
            const TyreForces pure_x = tyre.steady_forces(kappa, 0.0, load, mu);
            const TyreForces pure_y = tyre.steady_forces(0.0, alpha, load, mu);
            EXPECT_LE(std::abs(f.longitudinal), std::abs(pure_x.longitudinal) * (1 + tolerance) + 1e-9);
            EXPECT_LE(std::abs(f.lateral), std::abs(pure_y.lateral) * (1 + tolerance) + 1e-9);
            if (std::abs(kappa) > 0.2 && std::abs(alpha) > 0.1) {
                EXPECT_LT(std::abs(f.longitudinal), std::abs(pure_x.longitudinal));
                EXPECT_LT(std::abs(f.lateral), std::abs(pure_y.lateral));
            }
        }
    }
}

TEST(SimilarityTyre, NoForceWithoutLoad) {
    const SimilarityTyre tyre(truck_front_tyre());
    const TyreForces f = tyre.steady_forces(0.2, 0.1, 0.0, 0.8);
    EXPECT_EQ(f.longitudinal, 0.0);
    EXPECT_EQ(f.lateral, 0.0);
}

// Reference: first-order relaxation sigma d(alpha')/dx + alpha' = alpha (Pacejka sec. 7.2):
// after a step in slip angle at speed V the lateral force reaches 1 - exp(-V t / sigma) of its
// steady value in the linear range. Tolerance: 1 % of the steady force (atan vs linear slip).
TEST(SimilarityTyre, LateralForceBuildsUpOverTheRelaxationLength) {
    constexpr double tolerance = 0.01;
    const SimilarityTyre::Parameters p = truck_front_tyre();
    SimilarityTyre tyre(p);
    const double speed = 10.0, alpha = 0.005, load = p.reference_load;
    ContactKinematics k{speed, -speed * std::tan(alpha), speed, 0.8};
    const double steady = tyre.steady_forces(0.0, alpha, load, 0.8).lateral;
    const double dt = 1e-3;
    for (int n = 1; n <= 200; ++n) {
        tyre.advance(k, dt);
        const double t = n * dt;
        const double expected = steady * (1.0 - std::exp(-speed * t / p.lateral_relaxation_length));
        ASSERT_NEAR(tyre.forces(k, load).lateral, expected, tolerance * steady) << "t = " << t;
    }
}

// A locked wheel (no rolling) sliding at speed develops the sliding force and stays finite
// down to standstill: no chatter of the relaxed slip (its sign never flips while sliding).
TEST(SimilarityTyre, LockedWheelSlidesWithoutChatter) {
    const SimilarityTyre::Parameters p = truck_front_tyre();
    SimilarityTyre tyre(p);
    const double load = p.reference_load, dt = 5e-4;
    for (double speed = 20.0; speed > 0.0; speed -= 5.0 * dt) {
        const ContactKinematics k{speed, 0.0, 0.0, 0.8};
        tyre.advance(k, dt);
        const TyreForces f = tyre.forces(k, load);
        ASSERT_LE(f.longitudinal, 0.0) << "speed " << speed;
        ASSERT_GE(f.longitudinal, -0.8 * load * (1 + 1e-12));
    }
}

}  // namespace
}  // namespace cargodyn::vehicle
