// Kernels: normalisation, symmetry, compact support and gradient against finite differences.
// References: a kernel integrates to one over its support (Monaghan 1992, eq. 2.3); the first
// moment of the gradient gives -I, sum_j V_j (x_j - x_i) (x) grad_i W_ij = I (Monaghan 2005,
// Rep. Prog. Phys. 68:1703, eq. 2.13); the gradient is the derivative of the value.
// Tolerances: radial quadrature 1e-10 (Simpson, 20000 panels); lattice sums on a cubic lattice at
// the default h = 1.5 dx: 5e-3 for the sum and 1.5e-2 for the moment (the cubic spline's lattice
// error there is 1.0e-2), 1e-3 for the moment of Wendland C2, the default kernel (6e-4 measured;
// at h = 1.3 dx it is 2.1e-2, which would bias hydrostatic pressure by 2 %: why the default is
// 1.5); finite differences 1e-6 relative (central, step 1e-6 h).
#include "cargodyn/sph/kernel.hpp"

#include "cargodyn/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace cargodyn::sph {
namespace {

constexpr double h = 0.013;  // [m]

std::vector<Kernel> all_kernels() {
    std::vector<Kernel> k;
    for (auto keyword : kernel_keywords()) k.push_back(make_kernel(keyword, h));
    return k;
}

std::string name_of(const Kernel& k) {
    return std::string(std::visit([](const auto& x) { return x.keyword; }, k));
}

TEST(SphKernel, IntegratesToOne) {
    constexpr double tolerance = 1e-10;
    for (const Kernel& kernel : all_kernels()) {
        std::visit(
            [&](const auto& k) {
                const int panels = 20000;
                const double step = k.support_radius / panels;
                double sum = 0.0;
                for (int i = 0; i <= panels; ++i) {
                    const double r = i * step;
                    const double w = (i == 0 || i == panels) ? 1.0 : (i % 2 ? 4.0 : 2.0);
                    sum += w * 4.0 * std::numbers::pi * r * r * k.value(r);
                }
                EXPECT_NEAR(sum * step / 3.0, 1.0, tolerance) << name_of(kernel);
            },
            kernel);
    }
}

TEST(SphKernel, LatticeSumsGiveOneAndIdentityMoment) {
    constexpr double sum_tolerance = 5e-3;
    constexpr double moment_tolerance = 1.5e-2;
    constexpr double default_moment_tolerance = 1e-3;
    const double dx = h / 1.5;
    for (const Kernel& kernel : all_kernels()) {
        std::visit(
            [&](const auto& k) {
                double sum = 0.0;
                Mat3 moment = Mat3::Zero();
                const int n = static_cast<int>(std::ceil(k.support_radius / dx)) + 1;
                for (int i = -n; i <= n; ++i)
                    for (int j = -n; j <= n; ++j)
                        for (int l = -n; l <= n; ++l) {
                            const Vec3 xj = dx * Vec3(i, j, l);  // x_i at the origin
                            const Vec3 r = -xj;                  // x_i - x_j
                            sum += dx * dx * dx * k.value(r.norm());
                            moment += dx * dx * dx * xj * k.gradient(r).transpose();
                        }
                const double moment_error = (moment - Mat3::Identity()).cwiseAbs().maxCoeff();
                EXPECT_NEAR(sum, 1.0, sum_tolerance) << name_of(kernel);
                EXPECT_LT(moment_error, moment_tolerance) << name_of(kernel);
                if (std::holds_alternative<WendlandC2>(kernel)) {
                    EXPECT_LT(moment_error, default_moment_tolerance);
                }
            },
            kernel);
    }
}

TEST(SphKernel, ValueIsEvenAndGradientOdd) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-2.0 * h, 2.0 * h);
    for (const Kernel& kernel : all_kernels()) {
        std::visit(
            [&](const auto& k) {
                for (int t = 0; t < 200; ++t) {
                    const Vec3 r(u(rng), u(rng), u(rng));
                    EXPECT_EQ(k.gradient(r), -k.gradient(Vec3(-r)));
                    // radial: the gradient is parallel to r and points inwards (W decreases)
                    const Vec3 g = k.gradient(r);
                    EXPECT_LE(g.dot(r), 0.0);
                    EXPECT_NEAR(g.cross(r).norm(), 0.0, 1e-12 * (g.norm() * r.norm() + 1.0));
                }
            },
            kernel);
    }
}

TEST(SphKernel, VanishesAtAndBeyondSupport) {
    for (const Kernel& kernel : all_kernels()) {
        std::visit(
            [&](const auto& k) {
                EXPECT_DOUBLE_EQ(k.support_radius, 2.0 * h);
                for (double f : {1.0, 1.0 + 1e-12, 1.5, 10.0}) {
                    const double r = f * k.support_radius;
                    EXPECT_EQ(k.value(r), 0.0);
                    EXPECT_EQ(k.derivative(r), 0.0);
                    EXPECT_EQ(k.gradient(Vec3(r, 0.0, 0.0)), Vec3::Zero());
                }
                // continuous at the support edge and positive inside
                const double inside = k.support_radius * (1.0 - 1e-6);
                EXPECT_LT(k.value(inside), 1e-12 * k.value(0.0));
                EXPECT_GT(k.value(inside), 0.0);
            },
            kernel);
    }
}

TEST(SphKernel, GradientMatchesFiniteDifferences) {
    constexpr double tolerance = 1e-6;  // relative to the largest gradient
    const double step = 1e-6 * h;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.4 * h, 1.4 * h);
    for (const Kernel& kernel : all_kernels()) {
        std::visit(
            [&](const auto& k) {
                const double scale = std::abs(k.derivative(h));
                for (int t = 0; t < 200; ++t) {
                    const Vec3 r(u(rng), u(rng), u(rng));
                    if (r.norm() > 1.99 * h) continue;
                    Vec3 fd;
                    for (int d = 0; d < 3; ++d) {
                        Vec3 e = Vec3::Zero();
                        e[d] = step;
                        fd[d] = (k.value((r + e).norm()) - k.value((r - e).norm())) / (2 * step);
                    }
                    EXPECT_LT((k.gradient(r) - fd).norm(), tolerance * scale)
                        << name_of(kernel) << " at r = " << r.norm() / h << " h";
                    // derivative() is the radial derivative of value()
                    const double q = r.norm();
                    const double dr = (k.value(q + step) - k.value(q - step)) / (2 * step);
                    EXPECT_NEAR(k.derivative(q), dr, tolerance * scale);
                }
            },
            kernel);
    }
}

TEST(SphKernel, UnknownKeywordListsTheKnownOnes) {
    try {
        make_kernel("gaussian", h);
        FAIL() << "expected SimulationError";
    } catch (const SimulationError& e) {
        EXPECT_NE(std::string(e.what()).find("wendland_c2"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("cubic_spline"), std::string::npos);
    }
    EXPECT_THROW(make_kernel("wendland_c2", 0.0), SimulationError);
    EXPECT_DOUBLE_EQ(support_radius(make_kernel("cubic_spline", h)), 2.0 * h);
}

}  // namespace
}  // namespace cargodyn::sph
