// The DEM step's fast paths against their references, from the same state, under a motion that
// exercises every term (gravity, braking, roll with angular velocity and acceleration, walls,
// list rebuilds): both give the same bits in every particle field, the wall histories and the
// wrench. Tolerance: none.
// - The production step (DemStep::step: three parallel loops per step) against the reference
//   step (dem::ReferenceStep: one loop per stage): they run the same per-particle code
//   (dem_step_stages.hpp) in the same order.
// - The batched pair loop (the law in SIMD over gathered slots, pair_batch.hpp) against the
//   reference's scalar pair loop: each lane does the scalar operations in their order, without
//   fused multiply-add, so any difference is a bug in the gather, the kernel or the scatter.
// - Any thread count against one thread: a particle's pair sum has a fixed sequence, whichever
//   thread adds which share (DemStep, add_partner_share); with several threads some partners'
//   shares cross a block boundary and are replayed after the loop, so any difference is a bug
//   in that replay.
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
    bool two_materials = false;  ///< every other particle of a second, stiffer material
};

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.law << ", rolling friction " << c.rolling_friction << ", " << c.threads << " threads"
        << (c.two_materials ? ", two materials" : "");
}

std::string name_of(const testing::TestParamInfo<Case>& info) {
    const Case& c = info.param;
    return std::string(c.law) + (c.rolling_friction > 0 ? "_rolling" : "") +
           (c.two_materials ? "_two_materials" : "") + "_" + std::to_string(c.threads) + "threads";
}

/// Which step a cargo takes: the production step, or the reference step (stage by stage, with the
/// batched or, `scalar_pairs`, the scalar pair loop).
struct Variant {
    bool staged = false;
    bool scalar_pairs = false;  ///< implies staged: the scalar loop lives in the reference step
};

cargo::ParticleCargo make_cargo(const Case& c, Variant variant) {
    dem::Material m;  // the benchmark material: E = 5 MPa, nu 0.3, e 0.5, mu 0.5
    m.parameters<dem::LinearSpringDashpot>().normal_stiffness = 2e4;
    m.parameters<dem::HertzSjkr>().cohesion_energy_density = 5e4;  // the cohesive law's cases
    m.rolling_friction = c.rolling_friction;
    const auto tank = geometry::make_box_tank(0.12, 0.06, 0.06, 1, 0.0);
    cargo::FillSpec fill;
    fill.radius = 0.004;
    fill.density = m.density;
    fill.fill_fraction = 0.4;
    fill.seed = 7;
    auto config = test::config_for(m, c.law);
    auto particles = cargo::fill_lattice(tank, fill);
    if (c.two_materials) {
        dem::Material stiff = m;
        stiff.parameters<dem::HertzMindlin>().young_modulus = 2e7;
        stiff.parameters<dem::HertzSjkr>().young_modulus = 2e7;
        stiff.parameters<dem::LinearSpringDashpot>().normal_stiffness = 5e4;
        stiff.friction = 0.3;
        stiff.restitution = 0.8;
        config.materials.push_back(stiff);
        for (std::size_t i = 1; i < particles.size(); i += 2) particles.material[i] = 1;
    }
    const double dt = dem::stable_time_step(config, fill.radius, 0.1);
    cargo::ParticleCargo cargo(tank, std::move(particles), config, dt);
    if (variant.scalar_pairs)
        cargo.use_reference_step(dem::ReferencePairs::scalar);
    else if (variant.staged)
        cargo.use_reference_step(dem::ReferencePairs::batched);
    return cargo;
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

/// Run both from the same fill under the same motion and compare bits on the way; `fast` with
/// `fast_threads` threads if given, else c.threads.
void expect_same_run(const Case& c, Variant reference, Variant fast, int fast_threads = 0) {
    const int available = omp_get_max_threads();
    omp_set_num_threads(c.threads);
    auto a = make_cargo(c, reference);
    auto b = make_cargo(c, fast);
    const auto advance = [&](cargo::ParticleCargo& cargo, int threads, double t_end,
                             const auto& motion) {
        omp_set_num_threads(threads);
        cargo.advance(t_end, motion, t_end < 0.1 ? 5.0 : 0.0);
    };
    const int b_threads = fast_threads > 0 ? fast_threads : c.threads;
    std::size_t crossed = 0;
    ASSERT_GT(a.particles().size(), 300u);

    // fall and settle a little, then brake while rolling: walls, friction, every inertial term
    const auto braking = cargo::make_constant_acceleration(Vec3(-4.0, 0, 0), 0.02, Vec3(8, 0, 0));
    const auto roll = cargo::make_roll_sine(0.15, 2.0, Vec3::Zero());
    const auto motion = [&](double t) {
        TankMotion m = roll->at(t);
        const TankMotion br = braking->at(t);
        m.position = br.position;
        m.velocity = br.velocity;
        m.acceleration = br.acceleration;
        return m;
    };
    for (const double t_end : {0.05, 0.15, 0.3}) {
        advance(a, c.threads, t_end, motion);
        advance(b, b_threads, t_end, motion);
        crossed += b.dem().cross_share_count();
        expect_same_bits(a, b);
    }
    EXPECT_GT(b.dem().neighbors().build_count(), 2u) << "the lists were rebuilt on the way";
    EXPECT_GT(b.dem().contact_count(), 0u);
    if (b_threads > 1) {
        EXPECT_GT(crossed, 0u) << "some partners' shares crossed a thread block";
    }
    omp_set_num_threads(available);
}

const auto cases = testing::Values(
    Case{"hertz_mindlin", 0.0, 1}, Case{"hertz_mindlin", 0.0, 2}, Case{"hertz_mindlin", 0.05, 2},
    Case{"linear_spring_dashpot", 0.0, 2}, Case{"hertz_mindlin", 0.0, 2, true},
    Case{"linear_spring_dashpot", 0.05, 1, true}, Case{"hertz_sjkr", 0.0, 2},
    Case{"hertz_sjkr", 0.05, 1, true});

class FusedStep : public testing::TestWithParam<Case> {};

TEST_P(FusedStep, GivesTheStagedStepsBits) {
    expect_same_run(GetParam(), Variant{.staged = true}, Variant{.staged = false});
}

INSTANTIATE_TEST_SUITE_P(Laws, FusedStep, cases, name_of);

class BatchedPairs : public testing::TestWithParam<Case> {};

TEST_P(BatchedPairs, GiveTheScalarLoopsBits) {
    expect_same_run(GetParam(), Variant{.scalar_pairs = true}, Variant{.scalar_pairs = false});
}

INSTANTIATE_TEST_SUITE_P(Laws, BatchedPairs, cases, name_of);

// more threads than this machine's cores is fine: the point is the number of block boundaries
class PairSums : public testing::TestWithParam<int> {};

TEST_P(PairSums, DoNotDependOnTheThreadCount) {
    const Case one_thread{"hertz_mindlin", 0.05, 1, true};
    expect_same_run(one_thread, Variant{}, Variant{}, GetParam());
}

TEST_P(PairSums, DoNotDependOnTheThreadCountInTheScalarLoop) {
    const Case one_thread{"linear_spring_dashpot", 0.05, 1};
    expect_same_run(one_thread, Variant{.scalar_pairs = true}, Variant{.scalar_pairs = true},
                    GetParam());
}

INSTANTIATE_TEST_SUITE_P(Threads, PairSums, testing::Values(2, 3, 7));

}  // namespace
}  // namespace cargodyn
