// Granular material parameters and the per-material-pair table the contact laws read.
#pragma once

#include <cstdint>
#include <vector>

namespace cargodyn::dem {

/// Parameters of one granular material (and of its contact with the tank wall).
struct Material {
    double density = 2500.0;          ///< [kg/m^3]
    double young_modulus = 5e6;       ///< Hertz-Mindlin [Pa]
    double poisson_ratio = 0.3;       ///< Hertz-Mindlin [-]
    double normal_stiffness = 1e5;    ///< linear spring-dashpot [N/m]
    double tangential_stiffness_ratio = 2.0 / 7.0;  ///< linear: k_t / k_n [-]
    double restitution = 0.5;         ///< normal coefficient of restitution [-]
    double friction = 0.5;            ///< Coulomb coefficient with other particles [-]
    double wall_friction = 0.5;       ///< Coulomb coefficient with the tank wall [-]
    double rolling_friction = 0.0;    ///< rolling resistance coefficient [-]
};

/// Row-major table of pair parameters over materials 0..n-1 plus the wall as index n.
template <class Pair>
struct PairTable {
    std::size_t materials = 0;
    std::vector<Pair> pairs;  ///< (materials + 1)^2 entries
    const Pair& operator()(std::size_t a, std::size_t b) const {
        return pairs[a * (materials + 1) + b];
    }
    std::size_t wall() const { return materials; }
};

/// Build the table from the materials with Law::make_pair(a, b) and Law::make_wall_pair(a).
template <class Law>
PairTable<typename Law::Pair> make_pair_table(const std::vector<Material>& materials) {
    PairTable<typename Law::Pair> t;
    t.materials = materials.size();
    const std::size_t n = materials.size() + 1;
    t.pairs.resize(n * n);
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b) {
            if (a < t.materials && b < t.materials)
                t.pairs[a * n + b] = Law::make_pair(materials[a], materials[b]);
            else if (a < t.materials)
                t.pairs[a * n + b] = Law::make_wall_pair(materials[a]);
            else if (b < t.materials)
                t.pairs[a * n + b] = Law::make_wall_pair(materials[b]);
        }
    return t;
}

}  // namespace cargodyn::dem
