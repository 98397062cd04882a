// What every contact law reads of a granular material (the law-independent part), the contact a
// normal law is evaluated for, and the per-material-pair table the laws fill. A law's own
// parameters (stiffness, Young's modulus, cohesion) are declared in its leaf header and held by
// dem::Material (contact_law.hpp).
#pragma once

#include <cstdint>
#include <vector>

namespace cargodyn::dem {

/// The parameters of one granular material every law shares (and its contact with the wall).
struct GrainProperties {
    double density = 2500.0;        ///< [kg/m^3]
    double restitution = 0.5;       ///< normal coefficient of restitution [-]
    double friction = 0.5;          ///< Coulomb coefficient with other particles [-]
    double wall_friction = 0.5;     ///< Coulomb coefficient with the tank wall [-]
    double rolling_friction = 0.0;  ///< rolling resistance coefficient [-]
};

/// One contact as a normal law sees it (house-style B.6: the same law serves particle-particle
/// and particle-wall contact; the wall is a plane, radius_j = 0).
struct NormalContact {
    double overlap;           ///< [m], > 0
    double distance;          ///< between the centres, or from the centre to the wall [m]
    double radius_i;          ///< [m]
    double radius_j;          ///< [m]; 0 for the wall
    double effective_radius;  ///< r_i r_j / (r_i + r_j), or r_i for the wall [m]
    double effective_mass;    ///< [kg]
    double normal_speed;      ///< relative speed along the normal towards i, positive apart [m/s]
};

/// What a normal law gives for one contact.
struct NormalForce {
    double normal_force;   ///< on i along the normal, positive apart [N]
    /// The load the Coulomb cap and the rolling resistance see [N]: the normal force, or for a
    /// cohesive law its repulsive part only (LIGGGHTS' default, cohesion tangential_reduce off).
    double friction_load;
    double kt;  ///< tangential spring [N/m]
    double ct;  ///< tangential dashpot [N s/m]
};

/// Row-major table of a law's pair parameters over materials 0..n-1 plus the wall as index n.
template <class Law>
struct PairTable {
    using law = Law;
    std::size_t materials = 0;
    std::vector<typename Law::Pair> pairs;  ///< (materials + 1)^2 entries
    const typename Law::Pair& operator()(std::size_t a, std::size_t b) const {
        return pairs[a * (materials + 1) + b];
    }
    std::size_t wall() const { return materials; }
};

}  // namespace cargodyn::dem
