// Momentum balance of the exchanged cargo wrench: for a granular cargo (65 spheres, 5.4 t) in the
// tank of a truck braking at load case 3 (coupled through the Coupler, 1 s), the mean wrench of
// every interval must equal the weight minus the rate of change of the cargo's momentum,
// F = M g - dP/dt, and about the tank reference point O, T = sum r_i x m_i (g - a_O) - dL_rel/dt
// with L_rel the angular momentum about O of the velocities relative to O's translation (Newton
// and Euler for the particles: the walls are their only external contact, pair forces cancel).
// Momenta come from the particle states at the interval ends, turned into world velocities
// u = V_O + Omega x r + R v_rel (particles live in the tank frame), with the tank velocity at the
// end integrated from the interpolated accelerations the cargo was driven with.
// Tolerance: the cargo returns the plain mean of its step-end wrenches W_1..W_N, while velocity
// Verlet integrates with the trapezoidal rule, W_0/2 + W_1 + ... + W_N/2; the two differ by
// (W_N - W_0) / (2N), the interval averaging term, which enters the bound (up to 1.3 kN at the
// collisions of the surge, 2.5 % of M g). What remains is the O(h^2) of the frame forces
// (measured 4e-5 M g; bound 1e-4 M g) and, for the torque, the contact arm: each sphere turns
// about its own radius r while the overlap is delta, so a contact's torques miss delta n x F_t
// (delta up to 2.4 mm at 1 m/s impacts with k_n = 1e7 N/m, F_t up to mu k_n delta: 30 N m;
// measured 8e-4 M g x 1 m; bound 1.5e-3 M g x 1 m).

#include <gtest/gtest.h>

#include "support/measured.hpp"
#include "validation/cosim/cosim_scene.hpp"
#include <cstdio>
#include <omp.h>

namespace cargodyn {
namespace {

struct Momenta {
    Vec3 linear = Vec3::Zero();  ///< P [kg m/s, world]
    /// L_rel = sum r_i x m_i (u_i - V_O) + I_i omega_i, about O with velocities relative to O's
    /// translation [kg m^2/s, world]
    Vec3 angular = Vec3::Zero();
    Vec3 load_moment = Vec3::Zero();  ///< sum r_i x m_i (g - a_O) about O [N m, world]
};

Momenta momenta_of(const particles::ParticleSet& set, const TankMotion& tank, const Vec3& g) {
    Momenta out;
    const Mat3& r_tank_to_world = tank.rotation_tank_to_world;
    for (std::size_t i = 0; i < set.size(); ++i) {
        const Vec3 r = r_tank_to_world * set.x[i];
        const Vec3 u_rel = tank.angular_velocity.cross(r) + r_tank_to_world * set.v[i];
        const Vec3 spin_world = tank.angular_velocity + r_tank_to_world * set.omega[i];
        out.linear += set.mass[i] * (tank.velocity + u_rel);
        out.angular += r.cross(set.mass[i] * u_rel) + set.inertia[i] * spin_world;
        out.load_moment += r.cross(set.mass[i] * (g - tank.acceleration));
    }
    return out;
}

/// The tank motion at the end of an interval as the cargo was driven: the pose the interval
/// lands on, velocities integrated from the linearly interpolated accelerations.
TankMotion driven_end(const cargo::TankMotionInterval& iv) {
    const double h = iv.t_end - iv.t_begin;
    TankMotion m = iv.end;
    m.velocity = iv.begin.velocity + 0.5 * h * (iv.begin.acceleration + iv.end.acceleration);
    m.angular_velocity = iv.begin.angular_velocity +
                         0.5 * h * (iv.begin.angular_acceleration + iv.end.angular_acceleration);
    return m;
}

struct IntervalBalance {
    double time;
    Wrench mean;       ///< what the cargo returned [world]
    Wrench predicted;  ///< weight and momentum rates [world]
    Wrench averaging;  ///< (W_N - W_0) / (2N) [world]
};

/// The particle cargo with its momenta recorded around every advance.
class BalanceRecorder final : public cargo::CargoModel {
  public:
    explicit BalanceRecorder(cargo::GranularCargoModel& inner) : inner_(inner) {}

    cargo::CargoProperties properties() const override { return inner_.properties(); }
    Wrench advance(const cargo::TankMotionInterval& iv) override {
        const cargo::ParticleCargo& c = inner_.cargo();
        const Vec3 g = c.gravity_world();
        const Wrench w0 = rotate(iv.begin.rotation_tank_to_world, c.wrench());
        const Momenta before = momenta_of(c.particles(), iv.begin, g);
        const std::size_t steps_before = c.steps_taken();

        const Wrench mean = inner_.advance(iv);

        const cargo::ParticleCargo& a = inner_.cargo();
        const TankMotion end = driven_end(iv);
        const Wrench wn = rotate(end.rotation_tank_to_world, a.wrench());
        const Momenta after = momenta_of(a.particles(), end, g);
        const double h = iv.t_end - iv.t_begin;
        const double n = static_cast<double>(a.steps_taken() - steps_before);
        const double mass = particles::total_mass(a.particles());

        IntervalBalance b;
        b.time = iv.t_end;
        b.mean = mean;
        b.predicted.force = mass * g - (after.linear - before.linear) / h;
        b.predicted.torque =
            0.5 * (before.load_moment + after.load_moment) - (after.angular - before.angular) / h;
        b.averaging = {(wn.force - w0.force) / (2.0 * n), (wn.torque - w0.torque) / (2.0 * n)};
        balances.push_back(b);
        return mean;
    }
    std::vector<std::uint8_t> save_state() const override { return inner_.save_state(); }
    void restore_state(std::span<const std::uint8_t> s) override { inner_.restore_state(s); }
    double time() const override { return inner_.time(); }
    /// Only the coupler's interval calls are recorded; this test makes none other.
    cargo::CargoWrench advance_to(double t_end, const cargo::MotionFunction& motion) override {
        return inner_.advance_to(t_end, motion);
    }
    std::unique_ptr<cargo::CargoModel> clone() const override { return inner_.clone(); }
    std::string kind() const override { return inner_.kind(); }
    std::string label() const override { return inner_.label(); }

    std::vector<IntervalBalance> balances;

  private:
    cargo::GranularCargoModel& inner_;
};

void expect_balance(double rolling_friction) {
    omp_set_num_threads(1);  // a hundred particles: threads cost more than they save
    constexpr double force_residual = 1e-4;     // x M g
    constexpr double torque_residual = 1.5e-3;  // x M g x 1 m

    test::GranularCargoSpec scene;
    scene.rolling_friction = rolling_friction;
    cargo::GranularCargoModel cargo(std::make_unique<cargo::ParticleCargo>(test::make_granular_cargo(scene)));
    const cargo::CargoProperties properties = cargo.properties();
    const double weight = properties.mass * standard_gravity;
    BalanceRecorder recorder(cargo);
    const test::CoupledRun run =
        test::run_coupled(test::truck_18t(), recorder, {}, test::short_braking(1.0, 0.1, 3));

    ASSERT_GT(recorder.balances.size(), 900u);
    double largest_force = 0.0, largest_torque = 0.0;                    // |mean - predicted|
    double largest_force_residual = 0.0, largest_torque_residual = 0.0;  // / (M g)
    double largest_inertial = 0.0;  // |predicted - M g|: the comparison is not of weights
    // from the second interval on: the first starts from the forces of the last settling step,
    // which carry the settling's velocity damping
    for (std::size_t k = 1; k < recorder.balances.size(); ++k) {
        const IntervalBalance& b = recorder.balances[k];
        const Vec3 df = b.mean.force - b.predicted.force;
        const Vec3 dt = b.mean.torque - b.predicted.torque;
        for (int k = 0; k < 3; ++k) {
            EXPECT_LE(std::abs(df[k]), std::abs(b.averaging.force[k]) + force_residual * weight)
                << "force " << k << " at t = " << b.time;
            EXPECT_LE(std::abs(dt[k]), std::abs(b.averaging.torque[k]) + torque_residual * weight)
                << "torque " << k << " at t = " << b.time;
        }
        largest_force = std::max(largest_force, df.cwiseAbs().maxCoeff());
        largest_torque = std::max(largest_torque, dt.cwiseAbs().maxCoeff());
        largest_force_residual = std::max(largest_force_residual,
                                          (df - b.averaging.force).cwiseAbs().maxCoeff() / weight);
        largest_torque_residual = std::max(
            largest_torque_residual, (dt - b.averaging.torque).cwiseAbs().maxCoeff() / weight);
        largest_inertial =
            std::max(largest_inertial,
                     (b.predicted.force - properties.mass * Vec3(0, 0, -standard_gravity)).norm());
    }
    std::printf("%zu particles, %.0f kg; largest |mean - predicted| %.3g N, %.3g N m\n",
                static_cast<std::size_t>(properties.particles), properties.mass, largest_force,
                largest_torque);
    test::record_measuredf("after the averaging term %.2g M g and %.2g M g m; largest inertial "
                           "force %.3g kN",
                           largest_force_residual, largest_torque_residual, 1e-3 * largest_inertial);
    EXPECT_LT(largest_force_residual, force_residual);
    EXPECT_LT(largest_torque_residual, torque_residual);
    // the tank decelerated the cargo: its momentum changed by more than a tenth of its weight
    EXPECT_GT(largest_inertial, 0.1 * weight);
    (void)run;
}

TEST(CargoWrench, EqualsWeightMinusRateOfMomentumOverEachInterval) { expect_balance(0.0); }

// With rolling resistance the particles also take a couple from each wall contact; the wall must
// take its reaction, or the torque misses it (measured without: 9.9e-3 M g m, 13 times the bound).
TEST(CargoWrench, BalancesWithRollingResistanceToo) { expect_balance(0.1); }

}  // namespace
}  // namespace cargodyn
