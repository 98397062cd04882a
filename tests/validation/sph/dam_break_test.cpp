// Collapse of a water column (width a, height 2a: Martin & Moyce 1952, n^2 = 2, a = 2.25 in)
// onto the dry floor of a box tank 5a x 0.4a x 2.5a, quasi-two-dimensional (4 particles across),
// a / dx = 10 (800 particles), boundary-particle walls.
// Reference: Martin & Moyce 1952, Phil. Trans. R. Soc. A 244:312, table 2: front Z = z / a against
// T = t sqrt(2 g / a) (validation-data.md 2b). Measured: the foremost particle centre plus dx/2.
// Tolerance from issue 5: 10 % at every tabulated T from 1.63 on (T up to 3, where the front is
// 3.7 a). Earlier the experiment's gate removal delays the front: computed fronts lead there
// (validation-data.md 2b; Colagrossi & Landrini 2003, J. Comput. Phys. 191:448, fig. 6), here by
// 11.9 % at T = 1.19 and 10.6 % at T = 1.43, which the test records but does not hold to 10 %.
#include "support/measured.hpp"
#include "validation/sph/sph_scene.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace cargodyn {
namespace {

TEST(SphDamBreak, FrontFollowsMartinMoyceWithinTenPercent) {
    constexpr double tolerance = 0.10;
    constexpr double a = 0.05715;    // column width [m]
    constexpr double dx = a / 10.0;  // [m]: 10 particles across the column, 20 up
    constexpr double c0 = 20.0;      // [m/s]: 10 x sqrt(2 g 2a) = 15 m/s
    const auto config = test::water(dx, c0);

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
    const double table_t[] = {1.19, 1.43, 1.63, 1.83, 1.98, 2.20, 2.32, 2.51, 2.65, 2.83, 2.98};
    const double table_z[] = {1.44, 1.67, 1.89, 2.11, 2.33, 2.56, 2.78, 3.00, 3.22, 3.44, 3.67};
    constexpr int first_held = 2;  // T = 1.63
    std::string held, early;  // Z / Z_exp - 1 [%], held to the tolerance and recorded only
    for (int k = 0; k < 11; ++k) {
        cargo.advance(table_t[k] / time_scale, test::at_rest);
        double front = -1e300;
        for (const Vec3& p : cargo.particles().x) front = std::max(front, p.x());
        const double z = (front + 0.5 * dx - wall) / a;
        char lead[16];
        std::snprintf(lead, sizeof lead, "%+.1f", 100.0 * (z / table_z[k] - 1.0));
        std::string& list = k >= first_held ? held : early;
        list += (list.empty() ? "" : ", ") + std::string(lead);
        if (k >= first_held)
            EXPECT_NEAR(z, table_z[k], tolerance * table_z[k]) << "T = " << table_t[k];
        // gate-removal lag of the experiment: the front may lead, but not trail
        else
            EXPECT_GT(z, (1.0 - tolerance) * table_z[k]) << "T = " << table_t[k];
    }
    test::record_measuredf("Z / Z_exp - 1 from T = 1.63 to 2.98: %s %%; recorded only, T = 1.19 "
                           "and 1.43: %s %%", held.c_str(), early.c_str());
}

}  // namespace
}  // namespace cargodyn
