// Collapse of a water column (width a, height 2a: Martin & Moyce 1952, n^2 = 2, a = 2.25 in)
// onto the dry floor of a box tank 5a x 0.4a x 2.5a, quasi-two-dimensional (4 particles across),
// a / dx = 10 (800 particles), boundary-particle walls.
// Reference: Martin & Moyce 1952, Phil. Trans. R. Soc. A 244:312, table 2: front Z = z / a against
// T = t sqrt(2 g / a) (validation-data.md 2b). Measured: the foremost particle centre plus dx/2.
// Tolerance from issue 5: 10 % at every tabulated T from 1.63 on (T up to 3, where the front is
// 3.7 a). Earlier the experiment's gate removal delays the front: computed fronts lead there
// (validation-data.md 2b; Colagrossi & Landrini 2003, J. Comput. Phys. 191:448, fig. 6), here by
// 11.9 % at T = 1.19 and 10.6 % at T = 1.43, which the test records but does not hold to 10 %.
// Two liquids. On a no-slip floor (wall_viscosity_factor = 1) with alpha = 0.02 and delta = 0.1,
// the setting for a front on a dry floor, the front is held to the experiment within 10 %. The
// shipped default (free-slip walls, alpha = 0.01, delta = 0.02: chosen for the sloshing damping,
// docs/models/sph.md, "Dissipation") has no floor friction and less dissipation, and its front
// leads further: measured +13 % at T = 1.63 falling to +7 % at T = 2.98, against +9 % to -2 % on
// the no-slip floor. It is held to lead by at most 15 % from T = 1.63 on (the no-slip lead plus
// the 4-5 % that the floor friction is worth here) and to trail by at most 10 % anywhere: more
// dissipation than the experiment's would show as a trailing front.
#include "support/measured.hpp"
#include "validation/sph/sph_scene.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace cargodyn {
namespace {

constexpr double a = 0.05715;  // column width [m]
constexpr double table_t[] = {1.19, 1.43, 1.63, 1.83, 1.98, 2.20, 2.32, 2.51, 2.65, 2.83, 2.98};
constexpr double table_z[] = {1.44, 1.67, 1.89, 2.11, 2.33, 2.56, 2.78, 3.00, 3.22, 3.44, 3.67};
constexpr int first_held = 2;  // T = 1.63

/// Z / Z_exp - 1 of the front at each tabulated T, for the liquid `config` at a / dx = 10.
std::vector<double> front_errors(const sph::SphConfig& config) {
    const double dx = config.spacing;
    // the column, filled in a tank of its own size and moved into the tank's corner
    const auto column_tank = geometry::make_box_tank(a, 4 * dx, 2 * a, 1, 0.0);
    cargo::LiquidFillSpec spec;
    spec.depth = 2 * a;
    auto fill = cargo::fill_liquid(column_tank, config, spec);
    const Vec3 size(50 * dx, 4 * dx, 25 * dx);  // 5 a x 0.4 a x 2.5 a
    const Vec3 shift(-0.5 * size.x() + 0.5 * a, 0.0, -0.5 * size.z() + a);
    for (Vec3& p : fill.particles.x) p += shift;
    const auto tank = geometry::make_box_tank(size.x(), size.y(), size.z(), 1, 0.0);
    cargo::LiquidCargo cargo(tank, std::move(fill), config);

    const double wall = -0.5 * size.x();
    const double time_scale = std::sqrt(2.0 * standard_gravity / a);
    std::vector<double> errors;
    for (int k = 0; k < 11; ++k) {
        cargo.advance(table_t[k] / time_scale, test::at_rest);
        double front = -1e300;
        for (const Vec3& p : cargo.particles().x) front = std::max(front, p.x());
        const double z = (front + 0.5 * dx - wall) / a;
        errors.push_back(z / table_z[k] - 1.0);
    }
    return errors;
}

/// "+8.8, +7.7, ..." [%] of errors[first, last).
std::string percent_list(const std::vector<double>& errors, int first, int last) {
    std::string list;
    for (int k = first; k < last; ++k) {
        char lead[16];
        std::snprintf(lead, sizeof lead, "%+.1f", 100.0 * errors[k]);
        list += (list.empty() ? "" : ", ") + std::string(lead);
    }
    return list;
}

sph::SphConfig column_water() {
    constexpr double c0 = 20.0;  // [m/s]: 10 x sqrt(2 g 2a) = 15 m/s
    return test::water(a / 10.0, c0);  // 10 particles across the column, 20 up
}

TEST(SphDamBreak, FrontFollowsMartinMoyceWithinTenPercentOnANoSlipFloor) {
    constexpr double tolerance = 0.10;
    sph::SphConfig config = column_water();
    config.artificial_viscosity = 0.02;
    config.density_diffusion = 0.1;
    auto& walls = std::get<sph::BoundaryParticles::Parameters>(config.wall_parameters);
    walls.wall_viscosity_factor = 1.0;  // no-slip
    const std::vector<double> errors = front_errors(config);
    for (int k = 0; k < 11; ++k) {
        if (k >= first_held)
            EXPECT_LT(std::abs(errors[k]), tolerance) << "T = " << table_t[k];
        // gate-removal lag of the experiment: the front may lead, but not trail
        else
            EXPECT_GT(errors[k], -tolerance) << "T = " << table_t[k];
    }
    test::record_measuredf("Z / Z_exp - 1 from T = 1.63 to 2.98: %s %%; recorded only, T = 1.19 "
                           "and 1.43: %s %%", percent_list(errors, first_held, 11).c_str(),
                           percent_list(errors, 0, first_held).c_str());
}

TEST(SphDamBreak, ShippedFreeSlipFrontLeadsMartinMoyceByAtMostFifteenPercent) {
    constexpr double lead = 0.15, trail = 0.10;
    const std::vector<double> errors = front_errors(column_water());
    for (int k = 0; k < 11; ++k) {
        EXPECT_GT(errors[k], -trail) << "T = " << table_t[k];
        if (k >= first_held) {
            EXPECT_LT(errors[k], lead) << "T = " << table_t[k];
        }
    }
    test::record_measuredf("Z / Z_exp - 1 from T = 1.63 to 2.98: %s %%; T = 1.19 and 1.43: %s %%",
                           percent_list(errors, first_held, 11).c_str(),
                           percent_list(errors, 0, first_held).c_str());
}

}  // namespace
}  // namespace cargodyn
