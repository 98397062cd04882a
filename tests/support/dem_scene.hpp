// Small DEM scenes shared by the tests: a box tank and hand-placed spheres.
#pragma once

#include "cargodyn/cargo/particle_cargo.hpp"
#include "cargodyn/geometry/tank_builders.hpp"

#include <numbers>

namespace cargodyn::test {

/// Material with the linear spring-dashpot parameters used by several tests.
inline dem::Material linear_material(double restitution, double friction, double kn = 1e5) {
    dem::Material m;
    m.density = 2500.0;
    m.parameters<dem::LinearSpringDashpot>().normal_stiffness = kn;
    m.restitution = restitution;
    m.friction = friction;
    m.wall_friction = friction;
    return m;
}

inline dem::DemConfig config_for(const dem::Material& m, const char* law) {
    dem::DemConfig c;
    c.materials = {m};
    c.law = law;
    return c;
}

inline double sphere_mass(double radius, double density) {
    return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

/// Cargo in a closed box of the given size (centred on the origin) without gravity unless given.
inline cargo::ParticleCargo make_box_cargo(const Vec3& size, particles::ParticleSet set,
                                           const dem::DemConfig& config, double dt,
                                           const Vec3& gravity = Vec3::Zero()) {
    return cargo::ParticleCargo(geometry::make_box_tank(size.x(), size.y(), size.z(), 1, 0.0),
                                std::move(set), config, dt, gravity);
}

inline TankMotion at_rest(double) { return {}; }

}  // namespace cargodyn::test
