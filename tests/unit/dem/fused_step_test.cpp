// The fused DEM step (three parallel loops per step) against the staged step (one loop per
// stage), its reference: from the same state, under a motion that exercises every term (gravity,
// braking, roll with angular velocity and acceleration, walls, list rebuilds), both give the same
// bits in every particle field, the wall histories and the wrench. Tolerance: none — they run the
// same per-particle code in the same order, so any difference is a bug in the fused driver.
#include "cargodyn/cargo/lattice_fill.hpp"
#include "cargodyn/cargo/prescribed_motion.hpp"
#include "support/dem_scene.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <ostream>

namespace cargodyn {
namespace {

struct Case {
    const char* law;
    double rolling_friction;
    int threads;
};

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.law << ", rolling friction " << c.rolling_friction << ", " << c.threads << " threads";
}

cargo::ParticleCargo make_cargo(const Case& c, bool staged) {
    dem::Material m;  // the benchmark material: E = 5 MPa, nu 0.3, e 0.5, mu 0.5
    m.normal_stiffness = 2e4;
    m.rolling_friction = c.rolling_friction;
    const auto tank = geometry::make_box_tank(0.12, 0.06, 0.06, 1, 0.0);
    cargo::FillSpec fill;
    fill.radius = 0.004;
    fill.density = m.density;
    fill.fill_fraction = 0.4;
    fill.seed = 7;
    auto config = test::config_for(m, c.law);
    config.staged = staged;
    const double dt = dem::stable_time_step(config, fill.radius, 0.1);
    return cargo::ParticleCargo(tank, cargo::fill_lattice(tank, fill), config, dt);
}

void expect_same_bits(const cargo::ParticleCargo& a, const cargo::ParticleCargo& b) {
    const auto& p = a.particles();
    const auto& q = b.particles();
    ASSERT_EQ(p.size(), q.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_EQ(p.id[i], q.id[i]) << "order differs at " << i;
        ASSERT_EQ(p.x[i], q.x[i]) << "position of particle " << p.id[i];
        ASSERT_EQ(p.v[i], q.v[i]) << "velocity of particle " << p.id[i];
        ASSERT_EQ(p.omega[i], q.omega[i]) << "spin of particle " << p.id[i];
        ASSERT_EQ(p.force[i], q.force[i]) << "force on particle " << p.id[i];
        ASSERT_EQ(p.torque[i], q.torque[i]) << "torque on particle " << p.id[i];
        ASSERT_EQ(p.wall_history[i].count, q.wall_history[i].count);
        for (int h = 0; h < p.wall_history[i].count; ++h)
            ASSERT_EQ(p.wall_history[i].spring[h], q.wall_history[i].spring[h]);
    }
    EXPECT_EQ(a.wrench().force, b.wrench().force);
    EXPECT_EQ(a.wrench().torque, b.wrench().torque);
    EXPECT_EQ(a.dem().max_overlap(), b.dem().max_overlap());
    EXPECT_EQ(a.dem().contact_count(), b.dem().contact_count());
}

class FusedStep : public testing::TestWithParam<Case> {};

TEST_P(FusedStep, GivesTheStagedStepsBits) {
    const Case c = GetParam();
    const int available = omp_get_max_threads();
    omp_set_num_threads(c.threads);
    auto staged = make_cargo(c, true);
    auto fused = make_cargo(c, false);
    ASSERT_GT(staged.particles().size(), 300u);

    // fall and settle a little, then brake while rolling: walls, friction, every inertial term
    const auto braking = cargo::make_constant_acceleration(Vec3(-4.0, 0, 0), 0.02, Vec3(8, 0, 0));
    const auto roll = cargo::make_roll_sine(0.15, 2.0, Vec3::Zero());
    const auto motion = [&](double t) {
        TankMotion m = roll->at(t);
        const TankMotion b = braking->at(t);
        m.position = b.position;
        m.velocity = b.velocity;
        m.acceleration = b.acceleration;
        return m;
    };
    for (const double t_end : {0.05, 0.15, 0.3}) {
        staged.advance(t_end, motion, t_end < 0.1 ? 5.0 : 0.0);
        fused.advance(t_end, motion, t_end < 0.1 ? 5.0 : 0.0);
        expect_same_bits(staged, fused);
    }
    EXPECT_GT(fused.dem().neighbors().build_count(), 2u) << "the lists were rebuilt on the way";
    EXPECT_GT(fused.dem().contact_count(), 0u);
    omp_set_num_threads(available);
}

INSTANTIATE_TEST_SUITE_P(Laws, FusedStep,
                         testing::Values(Case{"hertz_mindlin", 0.0, 1}, Case{"hertz_mindlin", 0.0, 2},
                                         Case{"hertz_mindlin", 0.05, 2},
                                         Case{"linear_spring_dashpot", 0.0, 2}),
                         [](const auto& info) {
                             return std::string(info.param.law) +
                                    (info.param.rolling_friction > 0 ? "_rolling" : "") + "_" +
                                    std::to_string(info.param.threads) + "threads";
                         });

}  // namespace
}  // namespace cargodyn
