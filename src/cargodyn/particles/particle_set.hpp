// Particle state as a structure of arrays (house-style B.4): one vector per field, double precision.
// Positions and velocities are relative to the tank frame (architecture.md, tank-frame formulation).
#pragma once

#include "cargodyn/core/types.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace cargodyn::particles {

/// Tangential-spring history of one particle's wall contacts, keyed by mesh feature.
struct WallHistory {
    static constexpr int capacity = 4;  ///< a sphere in a box corner touches 3 walls
    std::array<std::uint32_t, capacity> feature{};
    /// tangential spring displacement [m, tank frame]; zeroed, as Eigen leaves a default Vec3
    /// uninitialised and the unused slots go into checkpoints
    std::array<Vec3, capacity> spring{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    static_assert(capacity == 4, "the initialiser of spring lists every slot");
    std::uint8_t count = 0;
};

/// All per-particle data. Every field is permuted together by permute() (see the field list there).
struct ParticleSet {
    // state, advanced by the integrator
    std::vector<Vec3> x;      ///< centre [m, tank frame]
    std::vector<Vec3> v;      ///< velocity relative to the tank frame [m/s, tank frame]
    std::vector<Vec3> omega;  ///< spin relative to the tank frame [rad/s, tank frame]
    std::vector<WallHistory> wall_history;  ///< written by the wall-contact stage

    // computed by the force stages
    std::vector<Vec3> force;   ///< contact force [N, tank frame]
    std::vector<Vec3> torque;  ///< contact torque about the centre [N m, tank frame]

    // constant per particle
    std::vector<double> radius;        ///< [m]
    std::vector<double> mass;          ///< [kg]
    std::vector<double> inertia;       ///< moment of inertia of the sphere, 2/5 m r^2 [kg m^2]
    std::vector<std::uint16_t> material;  ///< index into the material table
    std::vector<std::uint32_t> id;     ///< stable identity (creation order), for output and history

    std::size_t size() const { return x.size(); }
    /// Append a sphere at rest.
    void add(const Vec3& position, double radius, double density, std::uint16_t material = 0);
    void reserve(std::size_t n);
};

/// Reorder every field so that new[i] = old[order[i]].
void permute(ParticleSet& set, std::span<const std::uint32_t> order);

/// Reorder one per-particle array kept beside a set the same way: new[i] = old[order[i]].
template <class T>
void permute_array(std::vector<T>& field, std::span<const std::uint32_t> order) {
    std::vector<T> out(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) out[i] = field[order[i]];
    field.swap(out);
}

/// Total mass [kg].
double total_mass(const ParticleSet& set);
/// Mass-weighted centre [m, tank frame].
Vec3 centre_of_mass(const ParticleSet& set);
/// Kinetic energy of translation and rotation relative to the tank frame [J].
double kinetic_energy(const ParticleSet& set);
/// Inertia tensor about `point`, treating each particle as a solid sphere [kg m^2, tank frame].
Mat3 inertia_tensor(const ParticleSet& set, const Vec3& point);

}  // namespace cargodyn::particles
