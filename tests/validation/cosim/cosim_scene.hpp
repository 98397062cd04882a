// Small coupled scenes for the co-simulation validation tests: the 18 t truck of models/, a
// one-sphere cargo held on all sides by its box, a small settled granular cargo, and a coupled
// braking run through cosim::Coupler (as apps/cargodyn/coupled_run.cpp puts it together).
#pragma once

#include "cargodyn/cargo/lattice_fill.hpp"
#include "cargodyn/cosim/coupler.hpp"
#include "cargodyn/cargo/granular_cargo_model.hpp"
#include "cargodyn/scenario/vehicle_tables.hpp"
#include "cargodyn/vehicle/manoeuvre.hpp"
#include "cargodyn/vehicle/truck_mjcf.hpp"

#include <gtest/gtest.h>

#include "support/dem_scene.hpp"
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace cargodyn::test {

inline vehicle::TruckParameters truck_18t() {
    return scenario::load_truck_parameters(CARGODYN_SOURCE_DIR "/models/truck_18t.toml");
}

/// Straight braking from 20 m/s with load case `load_case` from `brake_start` [s], sampled every
/// millisecond (a whole number of vehicle steps for 0.5 and 0.25 ms steps), ended at `duration`.
inline vehicle::ManoeuvreConfig short_braking(double duration, double brake_start = 0.2,
                                              int load_case = 1) {
    vehicle::ManoeuvreConfig m;
    m.kind = vehicle::ManoeuvreKind::braking;
    m.entry_speed = 20.0;
    m.brake_torque = vehicle::brake_load_case(load_case);
    m.brake_start_time = brake_start;
    m.time_limit = duration;
    m.sample_rate = 1000.0;
    return m;
}

/// One heavy sphere in a cube of side 2 (radius - preload) centred at `centre` in the tank frame:
/// it presses on all six walls, so it moves with the tank like a body on stiff springs. Off the
/// tank reference point, so that its weight and inertia also load the exchanged torque.
struct SphereCargoSpec {
    double radius = 0.5;                 ///< [m]
    double mass = 10000.0;               ///< [kg]
    double preload = 2e-3;               ///< overlap with each wall at rest, before gravity [m]
    double normal_stiffness = 1e9;       ///< linear spring-dashpot k_n [N/m]
    double dt = 1e-4;                    ///< DEM step [s]
    Vec3 centre = Vec3(0.6, 0.1, -0.4);  ///< [m, tank frame]
};

inline cargo::ParticleCargo make_sphere_cargo(const SphereCargoSpec& s) {
    const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(s.radius, 3);
    dem::Material m = linear_material(0.3, 0.5, s.normal_stiffness);
    m.density = s.mass / volume;
    const double side = 2.0 * (s.radius - s.preload);
    geometry::TriangleMesh box = geometry::make_box_tank(side, side, side, 1, 0.0);
    for (Vec3& p : box.vertices) p += s.centre;
    particles::ParticleSet set;
    set.add(s.centre, s.radius, m.density);
    cargo::ParticleCargo cargo(std::move(box), std::move(set),
                               config_for(m, "linear_spring_dashpot"), s.dt,
                               Vec3(0.0, 0.0, -standard_gravity));
    cargo::SettlingParams settling;
    settling.max_time = 2.0;
    const auto result = cargo::settle(cargo, settling);
    EXPECT_TRUE(result.converged) << "sphere cargo did not settle in " << result.time << " s";
    return cargo;
}

/// A small granular cargo: spheres of 0.1 m filled to half height in a 2 m x 1 m x 1 m box and
/// settled; about a hundred particles of dense material, so that the cargo weighs several tonnes
/// and its surge acts on the truck. DEM step 1/16 of the contact duration, 1.25e-4 s, which
/// divides every exchange interval used (0.25 ms and up), so the cargo takes the same steps
/// whatever the interval.
struct GranularCargoSpec {
    double radius = 0.1;            ///< [m]
    double density = 20000.0;       ///< [kg/m^3]
    double normal_stiffness = 1e7;  ///< [N/m]
    double friction = 0.5;          ///< particle and wall [-]
    double rolling_friction = 0.0;  ///< rolling resistance coefficient [-]
    double fill_fraction = 0.5;     ///< [-]
    double dt = 1.25e-4;            ///< [s]
};

inline cargo::ParticleCargo make_granular_cargo(const GranularCargoSpec& s) {
    dem::Material m = linear_material(0.5, s.friction, s.normal_stiffness);
    m.density = s.density;
    m.rolling_friction = s.rolling_friction;
    const auto tank = geometry::make_box_tank(2.0, 1.0, 1.0, 1, 0.0);
    cargo::FillSpec fill;
    fill.radius = s.radius;
    fill.density = s.density;
    fill.fill_fraction = s.fill_fraction;
    auto set = cargo::fill_lattice(tank, fill);
    cargo::ParticleCargo cargo(tank, std::move(set), config_for(m, "linear_spring_dashpot"), s.dt,
                               Vec3(0.0, 0.0, -standard_gravity));
    cargo::SettlingParams settling;
    settling.max_time = 3.0;
    const auto result = cargo::settle(cargo, settling);
    EXPECT_TRUE(result.converged) << "granular cargo did not settle in " << result.time << " s";
    return cargo;
}

/// The truck parameters for a coupled run with cargo `properties`: the tank carries the cargo's
/// rigid twin (same mass, centre and inertia).
inline vehicle::TruckParameters coupled_truck(vehicle::TruckParameters truck,
                                              const cargo::CargoProperties& properties) {
    truck.tank.cargo = cosim::equivalent_rigid_body(properties, truck.tank.reference_point);
    return truck;
}

/// The truck model of a coupled run. With the rigid split it carries the rigid twin. Without it,
/// the cargo body keeps 1e-6 of the twin's mass and inertia (the whole cargo then acts through
/// the exchanged wrench alone) while the suspension and tyres keep the design position of the
/// loaded truck: the MJCF text is the loaded truck's with the cargo body's inertial replaced.
/// (Scaling the mass in the parameters instead would also move the spring references and the
/// static tyre loads to those of an empty truck.)
inline std::unique_ptr<vehicle::Truck> make_coupled_truck(const vehicle::TruckParameters& truck,
                                                          const cargo::CargoProperties& properties,
                                                          bool rigid_split) {
    const vehicle::TruckParameters loaded = coupled_truck(truck, properties);
    if (rigid_split) return std::make_unique<vehicle::Truck>(loaded);
    vehicle::TruckParameters light = loaded;
    constexpr double negligible = 1e-6;
    light.tank.cargo.mass *= negligible;
    light.tank.cargo.inertia *= negligible;
    light.tank.cargo.products *= negligible;
    const auto cargo_inertial = [](const std::string& text) {
        const std::size_t body =
            text.find(std::string("<body name=\"") + vehicle::mjcf_names::cargo_body + "\"");
        const std::size_t begin = text.find("<inertial", body);
        const std::size_t end = text.find("/>", begin) + 2;
        EXPECT_NE(body, std::string::npos);
        return std::pair{begin, end};
    };
    std::string text = vehicle::make_truck_mjcf(loaded);
    const std::string light_text = vehicle::make_truck_mjcf(light);
    const auto [b, e] = cargo_inertial(text);
    const auto [lb, le] = cargo_inertial(light_text);
    text.replace(b, e - b, light_text.substr(lb, le - lb));
    return std::make_unique<vehicle::Truck>(loaded, text);
}

struct CoupledRun {
    vehicle::ManoeuvreResult result;
    std::vector<cosim::ExchangeRecord> exchanges;
};

/// A manoeuvre of the truck coupled to `cargo` through the Coupler.
inline CoupledRun run_coupled(const vehicle::TruckParameters& truck, cargo::CargoModel& cargo,
                              const cosim::CouplerConfig& config,
                              const vehicle::ManoeuvreConfig& manoeuvre) {
    const cargo::CargoProperties properties = cargo.properties();
    cosim::Coupler coupler(cargo, config, properties);
    auto model = make_coupled_truck(truck, properties, config.rigid_split);
    CoupledRun run;
    coupler.hold_initial_wrench(*model);
    vehicle::Manoeuvre controller(*model, manoeuvre, vehicle::DriverParameters{});
    while (coupler.advance_interval(*model, controller)) {
    }
    run.result = controller.finish(*model);
    run.exchanges = coupler.records();
    return run;
}

/// Front and rear axle normal forces of one sample [N].
inline double front_axle_load(const vehicle::Sample& s) {
    return s.wheels[0].normal_force + s.wheels[1].normal_force;
}
inline double rear_axle_load(const vehicle::Sample& s) {
    return s.wheels[2].normal_force + s.wheels[3].normal_force;
}

/// Largest difference of a sampled quantity between two runs sampled at the same times.
template <class Quantity>
double largest_difference(const vehicle::ManoeuvreResult& a, const vehicle::ManoeuvreResult& b,
                          Quantity quantity) {
    EXPECT_EQ(a.samples.size(), b.samples.size());
    const std::size_t n = std::min(a.samples.size(), b.samples.size());
    double largest = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        EXPECT_DOUBLE_EQ(a.samples[k].time, b.samples[k].time);
        largest = std::max(largest, std::abs(quantity(a.samples[k]) - quantity(b.samples[k])));
    }
    return largest;
}

template <class Quantity>
double largest_value(const vehicle::ManoeuvreResult& a, Quantity quantity) {
    double largest = 0.0;
    for (const auto& s : a.samples) largest = std::max(largest, std::abs(quantity(s)));
    return largest;
}

}  // namespace cargodyn::test
