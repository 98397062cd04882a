#include "cargodyn/particles/particle_set.hpp"

#include <numbers>

namespace cargodyn::particles {

void ParticleSet::add(const Vec3& position, double r, double density, std::uint16_t mat) {
    const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    x.push_back(position);
    v.push_back(Vec3::Zero());
    omega.push_back(Vec3::Zero());
    wall_history.emplace_back();
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    radius.push_back(r);
    mass.push_back(m);
    inertia.push_back(0.4 * m * r * r);
    material.push_back(mat);
    id.push_back(static_cast<std::uint32_t>(id.size()));
}

void ParticleSet::reserve(std::size_t n) {
    x.reserve(n), v.reserve(n), omega.reserve(n), wall_history.reserve(n);
    force.reserve(n), torque.reserve(n), radius.reserve(n), mass.reserve(n);
    inertia.reserve(n), material.reserve(n), id.reserve(n);
}

void permute(ParticleSet& s, std::span<const std::uint32_t> order) {
    // the field list: every member of ParticleSet appears here once (tested)
    permute_array(s.x, order);
    permute_array(s.v, order);
    permute_array(s.omega, order);
    permute_array(s.wall_history, order);
    permute_array(s.force, order);
    permute_array(s.torque, order);
    permute_array(s.radius, order);
    permute_array(s.mass, order);
    permute_array(s.inertia, order);
    permute_array(s.material, order);
    permute_array(s.id, order);
}

double total_mass(const ParticleSet& s) {
    double m = 0.0;
    for (double mi : s.mass) m += mi;
    return m;
}

Vec3 centre_of_mass(const ParticleSet& s) {
    Vec3 c = Vec3::Zero();
    double m = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) c += s.mass[i] * s.x[i], m += s.mass[i];
    return m > 0.0 ? Vec3(c / m) : Vec3::Zero();
}

double kinetic_energy(const ParticleSet& s) {
    double e = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
        e += 0.5 * (s.mass[i] * s.v[i].squaredNorm() + s.inertia[i] * s.omega[i].squaredNorm());
    return e;
}

Mat3 inertia_tensor(const ParticleSet& s, const Vec3& point) {
    Mat3 j = Mat3::Zero();
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Vec3 r = s.x[i] - point;
        j += s.mass[i] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
        j += s.inertia[i] * Mat3::Identity();
    }
    return j;
}

}  // namespace cargodyn::particles
