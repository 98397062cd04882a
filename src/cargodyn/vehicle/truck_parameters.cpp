// Derived quantities of the truck parameters: total mass, centre of gravity, lever-rule axle loads.

#include "cargodyn/vehicle/truck_parameters.hpp"

#include <cmath>
#include "cargodyn/core/error.hpp"
#include <string>

namespace cargodyn::vehicle {

namespace {

/// Point masses of everything that is not a wheel or axle (the sprung bodies).
template <class F>
void for_each_sprung(const TruckParameters& t, F&& f) {
    f(t.frame.front);
    f(t.frame.rear);
    f(t.tank.shell);
    f(t.tank.cargo);
}

double unsprung_mass(const AxleParameters& a) { return a.mass + 2.0 * a.tyre.wheel_mass; }

}  // namespace

double total_mass(const TruckParameters& t) {
    double m = unsprung_mass(t.front_axle) + unsprung_mass(t.rear_axle);
    for_each_sprung(t, [&](const BodyMass& b) { m += b.mass; });
    return m;
}

std::array<double, 2> static_axle_loads(const TruckParameters& t) {
    // lever rule about the rear axle for the whole truck (the unsprung masses stand on their axle)
    const double l = wheelbase(t);
    const double g = t.gravity;
    double moment_about_rear = unsprung_mass(t.front_axle) * g * l;
    double weight = (unsprung_mass(t.front_axle) + unsprung_mass(t.rear_axle)) * g;
    for_each_sprung(t, [&](const BodyMass& b) {
        moment_about_rear += b.mass * g * (b.centre.x() - t.rear_axle.position_x);
        weight += b.mass * g;
    });
    const double front = moment_about_rear / l;
    return {front, weight - front};
}

double static_wheel_centre_height(const AxleParameters& axle, double axle_load) {
    return axle.tyre.unloaded_radius - 0.5 * axle_load / axle.tyre.vertical_stiffness;
}

Vec3 centre_of_gravity(const TruckParameters& t) {
    const auto loads = static_axle_loads(t);
    Vec3 first_moment = Vec3::Zero();
    double m = 0.0;
    const auto add_axle = [&](const AxleParameters& a, double load) {
        const double mu = unsprung_mass(a);
        first_moment += mu * Vec3(a.position_x, 0.0, static_wheel_centre_height(a, load));
        m += mu;
    };
    add_axle(t.front_axle, loads[0]);
    add_axle(t.rear_axle, loads[1]);
    for_each_sprung(t, [&](const BodyMass& b) {
        first_moment += b.mass * b.centre;
        m += b.mass;
    });
    return first_moment / m;
}

TruckParameters make_rigid(TruckParameters t) {
    t.rigid = true;
    for (AxleParameters* a : {&t.front_axle, &t.rear_axle}) {
        a->tyre.vertical_stiffness *= rigid_tyre_factor;
        // overdamped: the tread force C_Falpha(F_z) atan(rho / sigma) changes with the load at a
        // held deflection, which feeds energy into the bounce of a wheel near lift; with the
        // damping scaled like the stiffness the stiff truck's bounce grew on three wheels and
        // the last wheel lifted 3 % early (32.5 against 33.4 deg); at 10x that it is quasi-static
        a->tyre.vertical_damping *= 10.0 * rigid_tyre_factor;
        a->tyre.model = stiffened_tyre(a->tyre.model, rigid_tyre_factor);
    }
    return t;
}

double wheelbase(const TruckParameters& t) { return t.front_axle.position_x - t.rear_axle.position_x; }

void check_truck_parameters(const TruckParameters& t) {
    const auto fail = [](const std::string& what) { throw ScenarioError(what); };
    if (!(wheelbase(t) > 0.5)) fail("front axle must lie at least 0.5 m ahead of the rear axle");
    if (!(t.track > 0.2)) fail("track must exceed 0.2 m");
    const auto loads = static_axle_loads(t);
    if (!(loads[0] > 0.0) || !(loads[1] > 0.0))
        fail("centre of gravity lies outside the wheelbase: static axle loads " +
             std::to_string(loads[0]) + " N front, " + std::to_string(loads[1]) + " N rear");
    for (const AxleParameters* a : {&t.front_axle, &t.rear_axle}) {
        const double sprung = (a == &t.front_axle ? loads[0] : loads[1]) -
                              (a->mass + 2.0 * a->tyre.wheel_mass) * t.gravity;
        if (!(sprung > 0.0)) fail("an axle carries no sprung load; check the masses");
        if (!(static_wheel_centre_height(*a, a == &t.front_axle ? loads[0] : loads[1]) >
              0.5 * a->tyre.unloaded_radius))
            fail("tyre vertical stiffness too low: static deflection exceeds half the radius");
        if (!(a->roll_centre_height > 0.0)) fail("axle roll centre must lie above the ground");
    }
    if (!(t.timestep > 0.0 && t.timestep <= 2e-3)) fail("vehicle timestep must be in (0, 2e-3] s");
}

}  // namespace cargodyn::vehicle
