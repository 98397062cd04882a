// cargo::LiquidCargoModel: the liquid behind the co-simulation interface lands on each interval's end,
// returns the wrench in world axes about the tank reference point, refuses an interval that does
// not start at its time, continues from a saved state as it would have without the save, and
// starts from its state alone, so a clone (a `cargodyn serve` session) gives its bits.
// References: statics (a liquid at rest in a tank at rest puts its weight on the tank), the
// rotation of a wrench between frames, and the state itself. Tolerances: 2 % for the weight
// (averaged over 20 intervals, 2.5 acoustic periods 4 H / c0 of the freshly filled liquid), 1e-9
// relative for the rotation (round-off); none for the restart (the saved state carries the
// step's rates and the positions its neighbour lists were built at, so the restored run rebuilds
// and re-sorts when the uninterrupted one does) and none for the clone (the same state and the
// same lists give the same sums).
#include "cargodyn/cargo/liquid_cargo_model.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/tank_builders.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace cargodyn::cosim {
namespace {

/// Water (dx = 1 cm, c0 = 10 m/s) at rest in a box tank `l` x `w` x `h` filled to `depth` [m].
std::unique_ptr<cargo::LiquidCargo> liquid_in(double l, double w, double h, double depth) {
    sph::SphConfig c;
    c.spacing = 0.01;
    c.speed_of_sound = 10.0;
    const auto tank = geometry::make_box_tank(l, w, h, 1, 0.0);
    cargo::LiquidFillSpec spec;
    spec.depth = depth;
    return std::make_unique<cargo::LiquidCargo>(tank, cargo::fill_liquid(tank, c, spec), c);
}

std::unique_ptr<cargo::LiquidCargo> small_liquid() { return liquid_in(0.06, 0.04, 0.08, 0.04); }

/// A longer tank for the restart: 400 particles that slosh far enough to change cells.
std::unique_ptr<cargo::LiquidCargo> sloshing_liquid() { return liquid_in(0.2, 0.04, 0.1, 0.05); }

/// A tank at rest, turned by `yaw` [rad] about the world z axis.
cargo::TankMotionInterval at_rest(double t0, double t1, double yaw = 0.0) {
    cargo::TankMotionInterval i;
    i.t_begin = t0;
    i.t_end = t1;
    i.begin.rotation_tank_to_world = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
    i.end.rotation_tank_to_world = i.begin.rotation_tank_to_world;
    return i;
}

TEST(LiquidCargoModel, LandsOnTheIntervalEndAndCarriesTheWeight) {
    constexpr double tolerance = 0.02;
    cargo::LiquidCargoModel model(small_liquid());
    const double weight = model.properties().mass * standard_gravity;
    constexpr int intervals = 20;
    Vec3 mean = Vec3::Zero();
    for (int k = 0; k < intervals; ++k)
        mean += model.advance(at_rest(k * 1e-3, (k + 1) * 1e-3)).force / intervals;
    EXPECT_EQ(model.time(), intervals * 1e-3);
    EXPECT_NEAR(mean.z(), -weight, tolerance * weight);
    EXPECT_EQ(model.properties().particles, 6u * 4u * 4u);
}

TEST(LiquidCargoModel, WrenchIsInWorldAxes) {
    // a tank turned 90 degrees about z: a lateral tank-frame force shows up along world x
    constexpr double yaw = 0.5 * std::numbers::pi;
    cargo::LiquidCargoModel turned(small_liquid());
    auto tank_frame = small_liquid();
    cargo::TankMotionInterval i = at_rest(0.0, 0.01, yaw);
    i.begin.acceleration = i.end.acceleration = Vec3(0.0, 2.0, 0.0);  // world y = tank x
    const Wrench world = turned.advance(i);
    const auto push = [](double) {
        TankMotion m;
        m.acceleration = Vec3(2.0, 0.0, 0.0);  // the same push in tank axes
        return m;
    };
    const Wrench tank = tank_frame->advance(0.01, push);
    const Mat3 r = i.begin.rotation_tank_to_world;
    EXPECT_LT((world.force - r * tank.force).norm(), 1e-9 * tank.force.norm());
    EXPECT_LT((world.torque - r * tank.torque).norm(), 1e-9 * (tank.torque.norm() + 1.0));
}

TEST(LiquidCargoModel, RefusesAnIntervalThatDoesNotStartAtItsTime) {
    cargo::LiquidCargoModel model(small_liquid());
    EXPECT_THROW(model.advance(at_rest(0.5, 0.6)), SimulationError);
}

/// An interval of the tank pushed sideways at 3 m/s^2: the liquid sloshes and its lists rebuild.
cargo::TankMotionInterval pushed(double t0, double t1) {
    cargo::TankMotionInterval i = at_rest(t0, t1);
    i.begin.acceleration = i.end.acceleration = Vec3(8.0, 0.0, 0.0);
    return i;
}

TEST(LiquidCargoModel, ContinuesFromASavedStateAsWithoutTheSave) {
    cargo::LiquidCargoModel model(sloshing_liquid());
    for (int k = 0; k < 5; ++k) model.advance(pushed(k * 1e-3, (k + 1) * 1e-3));
    const auto saved = model.save_state();
    std::vector<Wrench> straight;
    for (int k = 5; k < 150; ++k) straight.push_back(model.advance(pushed(k * 1e-3, (k + 1) * 1e-3)));
    model.restore_state(saved);
    EXPECT_EQ(model.time(), 0.005);
    for (int k = 5; k < 150; ++k) {
        const Wrench again = model.advance(pushed(k * 1e-3, (k + 1) * 1e-3));
        const Wrench& w = straight[k - 5];
        for (int a = 0; a < 3; ++a) {
            EXPECT_EQ(std::bit_cast<std::uint64_t>(again.force[a]), std::bit_cast<std::uint64_t>(w.force[a]))
                << "interval " << k << ", force axis " << a;
            EXPECT_EQ(std::bit_cast<std::uint64_t>(again.torque[a]), std::bit_cast<std::uint64_t>(w.torque[a]))
                << "interval " << k << ", torque axis " << a;
        }
    }
}

TEST(LiquidCargoModel, StartsFromItsStateAloneSoItsCloneGivesTheSameBits) {
    // a cargo that has stepped, as a settled one has: its neighbour lists are from an earlier state
    auto settled = small_liquid();
    settled->advance(0.05, [](double) {
        TankMotion m;
        m.acceleration = Vec3(3.0, 0.0, 0.0);
        return m;
    });
    settled->set_time(0.0);
    cargo::LiquidCargoModel model(std::move(settled));
    const auto copy = model.clone();
    const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
    for (int k = 0; k < 10; ++k) {
        cargo::TankMotionInterval i = at_rest(k * 1e-3, (k + 1) * 1e-3);
        i.begin.acceleration = i.end.acceleration = Vec3(-3.0, 0.0, 0.0);  // braking: a surge
        const Wrench a = model.advance(i), b = copy->advance(i);
        for (int c = 0; c < 3; ++c) {
            ASSERT_EQ(bits(a.force[c]), bits(b.force[c]))
                << "interval " << k << ": " << a.force.transpose() << " against "
                << b.force.transpose();
            ASSERT_EQ(bits(a.torque[c]), bits(b.torque[c])) << "interval " << k;
        }
    }
}

}  // namespace
}  // namespace cargodyn::cosim
