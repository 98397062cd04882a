// The liquid's rollover threshold on the tilt table (issue 14): a liquid in a horizontal circular
// tank acts on the tank through the tank's axis, like a rigid load of its mass there, at any
// fill; in a rectangular tank it shifts with its tilted free surface. Fast checks with the
// quasi-static liquid (tests/support/quasi_static_liquid.hpp), and the particle liquid (SPH,
// the shipped scenarios of scenarios/rollover/) against them in the *Long suite (make validate).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>

#include "cargodyn/cosim/coupler.hpp"
#include "cargodyn/scenario/load_scenario.hpp"
#include "cargodyn/scenario/vehicle_tables.hpp"
#include "cargodyn/setup/cargo_setup.hpp"
#include "cargodyn/vehicle/manoeuvre.hpp"
#include "support/measured.hpp"
#include "support/quasi_static_liquid.hpp"

namespace cargodyn::test {
namespace {

constexpr double deg = std::numbers::pi / 180.0;
const std::filesystem::path rollover = CARGODYN_SOURCE_DIR "/scenarios/rollover";

/// The truck with `cargo` on its tank, coupled as `cargodyn run` couples it (the rigid twin in
/// the truck, the rest of the wrench exchanged every `interval`), through its manoeuvre.
vehicle::ManoeuvreSummary run_coupled(scenario::VehicleScenario vehicle, cargo::CargoModel& cargo,
                                      double interval = 1e-3) {
    const cargo::CargoProperties properties = cargo.properties();
    vehicle.truck.tank.cargo = cosim::equivalent_rigid_body(properties, vehicle.truck.tank.reference_point);
    cosim::CouplerConfig config;
    config.exchange_interval = interval;
    cosim::Coupler coupler(cargo, config, properties);
    vehicle::Truck truck(vehicle.truck);
    coupler.hold_initial_wrench(truck);
    vehicle::Manoeuvre manoeuvre(truck, vehicle.manoeuvre, vehicle.driver);
    while (coupler.advance_interval(truck, manoeuvre)) {
    }
    return manoeuvre.finish(truck).summary;
}

/// A shipped scenario's particle cargo (settled, or from the cache) through its manoeuvre, and
/// the cargo's mass (a liquid fill holds whole particles: a few per cent more than asked).
struct ParticleRun {
    vehicle::ManoeuvreSummary summary;
    double mass;
};
ParticleRun run_scenario(const std::string& name) {
    const scenario::Scenario s = scenario::load_scenario(rollover / (name + ".toml"));
    const auto cargo = setup::make_cargo_model(s, setup::make_settled_cargo(s, true));
    const double mass = cargo->properties().mass;
    return {run_coupled(*s.vehicle, *cargo, s.coupling->exchange_interval), mass};
}

/// The same scenario's truck and manoeuvre with another cargo model.
vehicle::ManoeuvreSummary run_scenario_with(const std::string& name, cargo::CargoModel& cargo) {
    const scenario::Scenario s = scenario::load_scenario(rollover / (name + ".toml"));
    return run_coupled(*s.vehicle, cargo);
}

/// A rigid cargo of `mass` on the tank's axis (the tank-frame origin), the truck alone.
vehicle::ManoeuvreSummary run_rigid_on_axis(const std::string& name, double mass) {
    scenario::VehicleScenario vehicle = *scenario::load_scenario(rollover / (name + ".toml")).vehicle;
    vehicle::BodyMass& body = vehicle.truck.tank.cargo;
    body.mass = mass;
    body.centre = vehicle.truck.tank.reference_point;
    body.inertia = Vec3(1000.0, 10000.0, 10000.0);  // the statics do not see it
    body.products = Vec3::Zero();
    return vehicle::run_manoeuvre(vehicle.truck, vehicle.manoeuvre, vehicle.driver).summary;
}

QuasiStaticLiquidSpec cylinder_liquid(double fill) {
    QuasiStaticLiquidSpec s;
    s.cylinder = true;
    s.radius = 0.9;
    s.fill = fill;
    return s;
}

QuasiStaticLiquidSpec box_liquid(double fill) {
    QuasiStaticLiquidSpec s;
    s.width = 2.1;
    s.height = 1.5;
    s.fill = fill;
    return s;
}

double lift_deg(const std::optional<double>& angle) { return angle ? *angle / deg : 0.0; }

double srt(const vehicle::ManoeuvreSummary& s) {
    EXPECT_TRUE(s.last_lift_angle.has_value()) << "no rollover up to the limit angle";
    return s.static_rollover_threshold;
}

// Reference: the pressure on a circular wall acts along its normals, through the axis, so the
// liquid's resultant passes through the axis at any tilt: a rigid load of the liquid's mass on
// the axis. The quasi-static liquid in the cylinder (its centroid swings on a circle about the
// axis, along gravity) must give that load's SRT at 30, 60 and 90 % fill. Tolerance 0.1 %: the
// same statics, through the exchange (measured: equal to 4 digits).
TEST(QuasiStaticRollover, CircularTankLiquidActsAtTheAxis) {
    const double axis = srt(run_rigid_on_axis("tilt_cyl3_liquid_60", 10000.0));
    for (const int fill : {30, 60, 90}) {
        QuasiStaticLiquidCargo liquid(cylinder_liquid(fill / 100.0));
        const double quasi = srt(run_scenario_with("tilt_cyl3_liquid_" + std::to_string(fill), liquid));
        record_measuredf("%d %%: %.4f g against %.4f g on the axis (ratio %.4f)", fill, quasi, axis,
                         quasi / axis);
        EXPECT_NEAR(quasi / axis, 1.0, 0.001) << fill << " % fill";
    }
}

// In a rectangular tank the free surface's tilt carries the liquid's centroid towards the low
// side (y_c = W^2 tan(phi) / (12 h) for small tilts, and exactly from the tilted fill beyond), so
// the liquid's SRT lies below that of its rigid twin (the same mass frozen at its centroid at
// rest), the more the shallower it is. Reference of the magnitude: the rigid twin at rest.
TEST(QuasiStaticRollover, RectangularTankLiquidFallsBelowItsRigidTwin) {
    for (const int fill : {30, 60, 90}) {
        const std::string name = "tilt_box1_liquid_" + std::to_string(fill);
        QuasiStaticLiquidCargo liquid(box_liquid(fill / 100.0));
        const double quasi = srt(run_scenario_with(name, liquid));
        scenario::VehicleScenario vehicle = *scenario::load_scenario(rollover / (name + ".toml")).vehicle;
        vehicle.truck.tank.cargo = cosim::equivalent_rigid_body(liquid.properties(),
                                                                vehicle.truck.tank.reference_point);
        const double twin = srt(vehicle::run_manoeuvre(vehicle.truck, vehicle.manoeuvre, vehicle.driver).summary);
        record_measuredf("%d %%: %.4f g, rigid twin %.4f g (ratio %.4f)", fill, quasi, twin, quasi / twin);
        EXPECT_LT(quasi, twin) << fill << " % fill";
    }
}

// The SPH liquid in the three-compartment cylinder against a rigid load of the same mass on the
// axis, on the same tilt table (issue 14: the three fills agree with each other and with it
// within 1 %). Runs the shipped scenarios: 6-20 minutes each on two cores.
TEST(RolloverLong, CircularTankSphLiquidActsAtTheAxis) {
    for (const int fill : {30, 60, 90}) {
        const std::string name = "tilt_cyl3_liquid_" + std::to_string(fill);
        const ParticleRun sph = run_scenario(name);
        const double axis = srt(run_rigid_on_axis(name, sph.mass));
        record_measuredf("%d %% (%.0f kg): %.4f g against %.4f g on the axis (ratio %.4f); lift of "
                         "%s at %.2f deg, last at %.2f deg", fill, sph.mass, srt(sph.summary), axis,
                         srt(sph.summary) / axis, sph.summary.first_lift_wheel.c_str(),
                         lift_deg(sph.summary.first_lift_angle), lift_deg(sph.summary.last_lift_angle));
        EXPECT_NEAR(srt(sph.summary) / axis, 1.0, 0.01) << fill << " % fill";
    }
}

// The SPH liquid in the box against the quasi-static tilted free surface with the same truck
// (issue 14: within 2 %): the tilt is slow enough that the liquid follows it at rest.
TEST(RolloverLong, RectangularTankSphLiquidFollowsItsTiltedFreeSurface) {
    for (const int fill : {30, 60, 90}) {
        const std::string name = "tilt_box1_liquid_" + std::to_string(fill);
        const ParticleRun run = run_scenario(name);
        // the same liquid: the particles' mass, and the volume they fill at their density
        QuasiStaticLiquidSpec spec = box_liquid(fill / 100.0 * run.mass / 10000.0);
        spec.mass = run.mass;
        QuasiStaticLiquidCargo liquid(spec);
        const double quasi = srt(run_scenario_with(name, liquid));
        const double sph = srt(run.summary);
        record_measuredf("%d %% (%.0f kg): SPH %.4f g, quasi-static %.4f g (ratio %.4f); SPH lift of "
                         "%s at %.2f deg, last at %.2f deg", fill, run.mass, sph, quasi, sph / quasi,
                         run.summary.first_lift_wheel.c_str(), lift_deg(run.summary.first_lift_angle),
                         lift_deg(run.summary.last_lift_angle));
        EXPECT_NEAR(sph / quasi, 1.0, 0.02) << fill << " % fill";
    }
}

}  // namespace
}  // namespace cargodyn::test
