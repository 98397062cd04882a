// The reduced cargo models (docs/models/reduced_cargo.md) against exact results: the sloshing
// theory's sums and table, the undamped liquid model's energy under a constant tank motion, the
// weight at the settled centre at rest, the static moment of the surface tilted by a/g, the
// granular bed's friction, stop and hysteresis, and the interface's promises (a restored state
// continues bit for bit; at rest the model is its rigid twin).
#include "cargodyn/cargo/reduced_granular_model.hpp"
#include "cargodyn/cargo/reduced_liquid_model.hpp"
#include "cargodyn/cargo/sloshing_theory.hpp"
#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/tank_builders.hpp"
#include "cargodyn/geometry/tilted_fill.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <numbers>

namespace cargodyn::cargo {
namespace {

constexpr double g = standard_gravity;
constexpr double pi = std::numbers::pi;

// The cube of the paper's runs with 10 t of water 0.99 m deep, one compartment.
constexpr double length = 4.8, width = 2.1, depth = 0.99, mass = 10000.0;

CargoProperties twin_of(double m, const Vec3& centre) {
    CargoProperties p;
    p.mass = m;
    p.centre_of_gravity = centre;
    p.inertia = Vec3(4000.0, 20000.0, 22000.0).asDiagonal();
    return p;
}

SloshCompartment box_compartment(int modes, double zeta) {
    SloshCompartment c;
    c.centre = Vec3(0.1, 0.0, -0.75 + 0.5 * depth);
    c.mass = mass;
    c.along = rectangular_tank_modes(length, depth, mass, modes, g);
    c.across = rectangular_tank_modes(width, depth, mass, modes, g);
    for (auto* list : {&c.along, &c.across})
        for (auto& m : *list) m.damping_ratio = zeta;
    return c;
}

ReducedLiquidModel box_model(int modes, double zeta) {
    const SloshCompartment c = box_compartment(modes, zeta);
    return ReducedLiquidModel(twin_of(mass, c.centre), {c}, geometry::make_box_tank(length, width, 1.5, 1, 0.0));
}

/// A tank that accelerates at `a` [world] without turning.
MotionFunction accelerating(const Vec3& a) {
    return [a](double t) {
        TankMotion m;
        m.acceleration = a;
        m.velocity = a * t;
        m.position = 0.5 * a * t * t;
        return m;
    };
}

// Reference: the potential-flow modes of a rectangular tank (Abramson, NASA SP-106, ch. 6):
// w_1^2 = g (pi/L) tanh(pi h/L); sum over all modes of m_n / w_n^2 is m L^2 / (12 h g), the
// static moment of the surface tilted by a/g (sum of 1/(2n-1)^4 = pi^4/96). Tolerance: 20 modes
// leave 2.6e-6 of the sum (its tail, 1/(6 39^3)); the frequency is the formula itself.
TEST(SloshingTheory, RectangularModesCloseTheStaticMoment) {
    const auto modes = rectangular_tank_modes(length, depth, mass, 20, g);
    EXPECT_NEAR(modes[0].frequency, std::sqrt(g * pi / length * std::tanh(pi * depth / length)), 1e-12);
    double moment = 0.0, moved = 0.0;
    for (const auto& m : modes) moment += m.mass / (m.frequency * m.frequency), moved += m.mass;
    EXPECT_NEAR(moment, mass * length * length / (12.0 * depth * g), 4e-6 * moment);
    EXPECT_LT(moved, mass);
    // one mode holds 96 / pi^4 = 98.6 % of it, two 99.8 % (the figures of the header)
    const auto two = rectangular_tank_modes(length, depth, mass, 2, g);
    const double first = two[0].mass / std::pow(two[0].frequency, 2) / moment;
    EXPECT_GT(first, 0.985);
    EXPECT_GT(first + two[1].mass / std::pow(two[1].frequency, 2) / moment, 0.997);
    test::record_measuredf("20 modes: %.7f of m L^2/(12 h g); one mode %.4f, two %.4f", moment * 12.0 * depth * g / (mass * length * length),
                           first, first + two[1].mass / std::pow(two[1].frequency, 2) / moment);
}

// Reference: the Ritz values of the horizontal cylinder's first transverse mode at h/D = 0.5,
// w^2 R / g = 1.3557, m_1/m = 0.569 (Budiansky 1960; McIver 1989), and their table elsewhere;
// the pendulum hinged on the axis, of length g / w^2, as the spring-mass at its bob.
// Tolerance: round-off; the interpolation midway between 0.5 and 0.6 is the table's mean.
TEST(SloshingTheory, CylinderTransverseModeFromTheRitzTable) {
    const double r = 0.9;
    const SloshMode half = circular_cylinder_transverse_mode(r, r, mass, g);
    EXPECT_NEAR(half.frequency * half.frequency * r / g, 1.3557, 1e-12);
    EXPECT_NEAR(half.mass / mass, 0.569, 1e-12);
    EXPECT_NEAR(half.height, 4.0 * r / (3.0 * pi) - r / 1.3557, 1e-9);
    const SloshMode between = circular_cylinder_transverse_mode(r, 1.1 * r, mass, g);
    EXPECT_NEAR(between.frequency * between.frequency * r / g, 0.5 * (1.3557 + 1.5075), 1e-9);
    EXPECT_THROW(circular_cylinder_transverse_mode(r, 1.7 * r, mass, g), ScenarioError);
    EXPECT_NEAR(circular_fill_depth(r, 0.5), r, 1e-9);
    test::record_measuredf("h/D 0.5: w^2 R/g %.4f, m1/m %.3f; h/D 0.55: w^2 R/g %.4f", half.frequency * half.frequency * r / g,
                           half.mass / mass, between.frequency * between.frequency * r / g);
}

// Reference: without damping and with a tank that does not turn, a mode's energy in the tank
// frame, m (v^2/2 + w^2 q^2/2 - q f), is conserved for a constant specific force f.
// Tolerance: Runge-Kutta's error over 20 s at 1/50 of the shortest period, far below 1e-8.
TEST(ReducedLiquid, UndampedEnergyIsConservedUnderConstantAcceleration) {
    ReducedLiquidModel model = box_model(2, 0.0);
    const Vec3 a(1.5, -0.8, 0.0);
    const Vec3 f = Vec3(0.0, 0.0, -g) - a;
    model.advance_to(0.001, accelerating(a));
    const double start = model.mode_energy(f);
    const double scale = mass * a.squaredNorm() / 1.0;  // the order of the energies involved
    for (int k = 1; k <= 200; ++k) model.advance_to(0.001 + 0.1 * k, accelerating(a));
    EXPECT_NEAR(model.mode_energy(f), start, 1e-8 * scale);
    test::record_measuredf("energy drift over 20 s: %.2e of m a^2", std::abs(model.mode_energy(f) - start) / scale);
    EXPECT_GT(model.kinetic_energy(), 0.0);  // it is sloshing
}

// Reference: a liquid at rest in a level tank presses on it with its weight at its centre.
// Tolerance: exact (the modes stay at rest; round-off of the twin's Simpson rule).
TEST(ReducedLiquid, AtRestGivesTheWeightAtTheSettledCentre) {
    ReducedLiquidModel model = box_model(2, 0.005);
    const CargoWrench w = model.advance_to(2.0, accelerating(Vec3::Zero()));
    const Vec3 weight(0.0, 0.0, -mass * g);
    const Vec3 centre = box_compartment(2, 0.005).centre;
    EXPECT_LT((w.world.force - weight).norm(), 1e-9 * mass * g);
    EXPECT_LT((w.world.torque - centre.cross(weight)).norm(), 1e-9 * mass * g);
    for (double q : model.displacements()) EXPECT_EQ(q, 0.0);
    test::record_measuredf("force error %.1e N, torque error %.1e N m", (w.world.force - weight).norm(),
                           (w.world.torque - centre.cross(weight)).norm());
}

// Reference: under a steady lateral acceleration a the free surface tilts by a/g, which moves
// the liquid's centre by dy = (a/g) W^2 / (12 h) (linear; shared/reference/validation-data.md),
// and the liquid then presses as a rigid body at its moved centre. Tolerance: two modes hold
// 99.8 % of the static moment (the test above), so 0.3 %; the wrench at the moved centre to the
// decay left after 60 s at zeta = 0.2 (1e-6).
TEST(ReducedLiquid, SteadyLateralAccelerationTiltsTheSurfaceByAOverG) {
    ReducedLiquidModel model = box_model(2, 0.2);
    const Vec3 a(0.0, 1.0, 0.0);
    const CargoWrench w = model.advance_to(60.0, accelerating(a));
    const Vec3 shift = model.centre_of_gravity() - box_compartment(2, 0.2).centre;
    const double expected = -a.y() / g * width * width / (12.0 * depth);  // the liquid gathers at -y
    EXPECT_NEAR(shift.y(), expected, 3e-3 * std::abs(expected));
    EXPECT_NEAR(shift.x(), 0.0, 1e-12);
    // the last interval's mean wrench: the whole mass at the moved centre
    const CargoWrench last = model.advance_to(60.01, accelerating(a));
    const Vec3 force = mass * (Vec3(0.0, 0.0, -g) - a);
    EXPECT_LT((last.tank.force - force).norm(), 1e-6 * force.norm());
    EXPECT_LT((last.tank.torque - model.centre_of_gravity().cross(force)).norm(), 1e-6 * force.norm());
    test::record_measuredf("shift %.5f m against (a/g) W^2/(12 h) = %.5f m (ratio %.4f)", shift.y(), expected, shift.y() / expected);
    (void)w;
}

// Reference: in a circular section the wall pressure acts through the tank axis, so a liquid
// under a steady lateral acceleration presses on the tank like a load on the axis: no moment
// about it (the identity of the rollover tests, docs/models/rollover.md). The transverse mode
// hangs from the axis; its static moment m_1 g/w_1^2 falls short of the liquid's m d (d its
// centre's depth below the axis) by what the higher modes hold: 1.1 % at h/D = 0.5 (Ritz values).
// Tolerance: 2 % of the frozen load's moment about the axis.
TEST(ReducedLiquid, CylinderLiquidPressesThroughTheAxis) {
    const double r = 0.9, m = 3000.0;
    SloshCompartment c;
    c.centre = Vec3(0.0, 0.0, -4.0 * r / (3.0 * pi));  // half full, the axis at the origin
    c.mass = m;
    c.across = {circular_cylinder_transverse_mode(r, r, m, g)};
    c.across[0].damping_ratio = 0.3;
    ReducedLiquidModel model(twin_of(m, c.centre), {c}, geometry::make_cylinder_tank(r, 1.6, 1, 0.0, 48));
    const Vec3 a(0.0, 1.0, 0.0);
    model.advance_to(30.0, accelerating(a));
    const CargoWrench w = model.advance_to(30.01, accelerating(a));
    const double frozen = std::abs(c.centre.cross(Vec3(m * (Vec3(0.0, 0.0, -g) - a))).x());
    EXPECT_LT(std::abs(w.tank.torque.x()), 0.02 * frozen);
    test::record_measuredf("moment about the axis %.1f N m, %.4f of the frozen load's %.0f N m",
                           w.tank.torque.x(), std::abs(w.tank.torque.x()) / frozen, frozen);
}

// Reference: the interface's promise (cargo_model.hpp): a restored state continues bit for bit,
// and a clone is the same model in the same state.
TEST(ReducedLiquid, RestoredStateContinuesBitForBit) {
    ReducedLiquidModel model = box_model(2, 0.01);
    const auto shake = [](double t) {
        TankMotion m;
        m.acceleration = Vec3(2.0 * std::sin(3.0 * t), 1.5 * std::cos(2.0 * t), 0.0);
        return m;
    };
    model.advance_to(1.0, shake);
    const auto state = model.save_state();
    auto copy = model.clone();
    const CargoWrench a = model.advance_to(2.0, shake);
    ReducedLiquidModel other = box_model(2, 0.01);
    other.restore_state(state);
    const CargoWrench b = other.advance_to(2.0, shake);
    const CargoWrench c = copy->advance_to(2.0, shake);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(a.world.force[k]), std::bit_cast<std::uint64_t>(b.world.force[k]));
        EXPECT_EQ(std::bit_cast<std::uint64_t>(a.world.torque[k]), std::bit_cast<std::uint64_t>(c.world.torque[k]));
    }
    EXPECT_THROW(other.restore_state(std::span(state).first(8)), SimulationError);
    test::record_measured("restored and cloned: the same bits");
}

// Reference: the coupler subtracts mean_rigid_cargo_wrench of the interval; the reduced model's
// twin part is that, so at rest the exchanged wrench is zero exactly.
TEST(ReducedLiquid, AtRestAnIntervalIsTheTwinsWrench) {
    ReducedLiquidModel model = box_model(2, 0.01);
    TankMotionInterval iv;
    iv.t_begin = 0.0, iv.t_end = 0.001;
    const Wrench w = model.advance(iv);
    const Wrench twin = mean_rigid_cargo_wrench(model.properties(), iv, Vec3(0.0, 0.0, -g));
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(w.force[k], twin.force[k]);
        EXPECT_EQ(w.torque[k], twin.torque[k]);
    }
    iv.t_begin = 0.5, iv.t_end = 0.501;
    EXPECT_THROW(model.advance(iv), SimulationError);
    test::record_measured("the twin's wrench to the bit");
}

TEST(ReducedLiquid, ModesThatMoveMoreThanTheLiquidAreRefused) {
    SloshCompartment c = box_compartment(2, 0.0);
    c.along[0].mass = 2.0 * mass;
    EXPECT_THROW(ReducedLiquidModel(twin_of(mass, c.centre), {c}, geometry::make_box_tank(length, width, 1.5, 1, 0.0)),
                 SimulationError);
    test::record_measured("refused with SimulationError");
}

HeapCompartment box_bed() {
    HeapCompartment c;
    c.centre = Vec3(0.0, 0.0, -0.75 + 0.33);
    c.mass = mass;
    c.length = length, c.width = width, c.height = 1.5, c.depth = 0.66, c.surface_height = 0.33;
    return c;
}

ReducedGranularModel bed_model(const HeapParameters& p) {
    const HeapCompartment c = box_bed();
    return ReducedGranularModel(twin_of(mass, c.centre), {c}, p, geometry::make_box_tank(length, width, 1.5, 1, 0.0));
}

// Reference: the bed's surface tilted by b in a rectangular section is a wedge: its centroid is
// the tilted liquid's of geometry/tilted_fill (rectangle_liquid, exact). Tolerance: round-off of
// the bisection there (1e-9 m).
TEST(ReducedGranular, HeapShiftIsTheTiltedSectionsCentroid) {
    const HeapCompartment c = box_bed();
    const double slope = 0.2;
    const Vec3 shift = heap_shift(c, 0.0, slope);
    const auto level = geometry::rectangle_liquid(c.width, c.height, c.depth / c.height, 0.0).centroid;
    const auto tilted = geometry::rectangle_liquid(c.width, c.height, c.depth / c.height, slope).centroid;
    EXPECT_NEAR(shift.y(), tilted.y - level.y, 1e-9);
    EXPECT_NEAR(shift.z(), tilted.z - level.z, 1e-9);
    EXPECT_NEAR(max_heap_slope(c, true), std::atan(2.0 * 0.66 / length), 1e-12);
    test::record_measuredf("dy %.6f m, dz %.6f m against %.6f, %.6f", shift.y(), shift.z(), tilted.y - level.y, tilted.z - level.z);
}

// Reference: Coulomb's law: a bed whose floor friction holds a/g < mu does not move; the model
// is then its rigid twin exactly. Beyond mu (clearance 0.1 m) it slides to the stop and stays,
// pressed into it by between (a/g - mu) g / w^2 and (a/g + mu) g / w^2: friction holds any
// share of the push once the bed is at rest.
TEST(ReducedGranular, FrictionHoldsTheBedUntilItSlipsToTheStop) {
    HeapParameters p;
    p.friction = 0.4, p.clearance_along = 0.1, p.repose_angle_along_deg = 80.0;
    ReducedGranularModel held = bed_model(p);
    held.advance_to(2.0, accelerating(Vec3(-0.3 * g, 0.0, 0.0)));
    EXPECT_EQ(held.slide(0).first, 0.0);
    ReducedGranularModel slipping = bed_model(p);
    slipping.advance_to(3.0, accelerating(Vec3(-0.6 * g, 0.0, 0.0)));
    const double omega = 2.0 * pi * p.stop_frequency_hz;
    EXPECT_GE(slipping.slide(0).first, 0.1 + (0.6 - 0.4) * g / (omega * omega) - 1e-9);
    EXPECT_LE(slipping.slide(0).first, 0.1 + (0.6 + 0.4) * g / (omega * omega) + 1e-9);
    EXPECT_NEAR(slipping.kinetic_energy(), 0.0, 1e-6);
    test::record_measuredf("held at 0.3 g: slide %.1e m; at 0.6 g: %.4f m", held.slide(0).first, slipping.slide(0).first);
}

// Reference: the hysteresis of a granular surface: beyond the repose angle it flows until it
// stands at the repose (the flowing heap's momentum carries it a little past, never past the
// apparent horizontal); back inside the repose it stays (docs/results.md: a bed shifted by a
// turn stays shifted). Tolerance: the bounds are exact; at rest means no kinetic energy left.
TEST(ReducedGranular, AShiftedBedStaysShifted) {
    HeapParameters p;
    p.friction = 2.0, p.repose_angle_across_deg = 20.0;
    ReducedGranularModel model = bed_model(p);
    const double a = 0.5 * g;  // the apparent gravity leans 26.6 deg, 6.6 past the repose
    model.advance_to(3.0, accelerating(Vec3(0.0, -a, 0.0)));  // the bed leans to +y
    const double slope = model.slopes(0).second;
    EXPECT_GE(slope, std::atan(0.5) - 20.0 * pi / 180.0 - 1e-9);
    EXPECT_LT(slope, 20.0 * pi / 180.0);  // not so far that it flows back when the push ends
    EXPECT_EQ(model.kinetic_energy(), 0.0);
    model.advance_to(6.0, accelerating(Vec3::Zero()));
    EXPECT_EQ(model.slopes(0).second, slope);
    EXPECT_GT(model.centre_of_gravity().y(), 0.05);
    test::record_measuredf("slope %.2f deg under 26.57 deg (repose 20), %.2f deg after", slope * 180.0 / pi, model.slopes(0).second * 180.0 / pi);
}

TEST(ReducedGranular, AtRestGivesTheWeightAtTheSettledCentre) {
    ReducedGranularModel model = bed_model(HeapParameters{});
    const CargoWrench w = model.advance_to(1.0, accelerating(Vec3::Zero()));
    const Vec3 weight(0.0, 0.0, -mass * g);
    EXPECT_LT((w.world.force - weight).norm(), 1e-9 * mass * g);
    EXPECT_LT((w.world.torque - box_bed().centre.cross(weight)).norm(), 1e-9 * mass * g);
    test::record_measuredf("force error %.1e N", (w.world.force - weight).norm());
}

}  // namespace
}  // namespace cargodyn::cargo
