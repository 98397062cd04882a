// Small liquid scenes shared by the SPH validation tests: a box tank filled to a depth, pressure
// by layer, free-surface samples and a lateral-acceleration motion.
#pragma once

#include "cargodyn/cargo/liquid_cargo.hpp"
#include "cargodyn/geometry/tank_builders.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace cargodyn::test {

/// Liquid of density 1000 kg/m^3 at spacing dx with the defaults of SphConfig.
inline sph::SphConfig water(double dx, double speed_of_sound) {
    sph::SphConfig c;
    c.spacing = dx;
    c.speed_of_sound = speed_of_sound;
    return c;
}

/// Box tank (centred on the origin) of interior size `size`, filled to `depth` from the floor.
inline cargo::LiquidCargo box_of_liquid(const Vec3& size, double depth, const sph::SphConfig& c) {
    const auto tank = geometry::make_box_tank(size.x(), size.y(), size.z(), 1, 0.0);
    cargo::LiquidFillSpec spec;
    spec.depth = depth;
    return cargo::LiquidCargo(tank, cargo::fill_liquid(tank, c, spec), c);
}

/// Tank at rest.
inline TankMotion at_rest(double) { return TankMotion{}; }

/// Mean pressure of the particles in each lattice layer of thickness dx above `floor` [Pa].
inline std::vector<double> layer_pressure(const cargo::LiquidCargo& cargo, double floor,
                                          int layers) {
    const double dx = cargo.sph().config().spacing;
    std::vector<double> sum(layers, 0.0);
    std::vector<int> count(layers, 0);
    const auto& eos = cargo.sph().equation_of_state();
    for (std::size_t i = 0; i < cargo.particles().size(); ++i) {
        const int k = static_cast<int>(std::floor((cargo.particles().x[i].z() - floor) / dx));
        if (k < 0 || k >= layers) continue;
        sum[k] += eos.pressure(cargo.fluid().density[i]);
        ++count[k];
    }
    for (int k = 0; k < layers; ++k) sum[k] = count[k] ? sum[k] / count[k] : 0.0;
    return sum;
}

/// Highest particle centre [m].
inline double top_of_liquid(const cargo::LiquidCargo& cargo) {
    double z = -1e300;
    for (const Vec3& p : cargo.particles().x) z = std::max(z, p.z());
    return z;
}

/// Least-squares slope of the highest particle in each x bin of width dx against x [-].
inline double free_surface_slope(const cargo::LiquidCargo& cargo, double x_min, double x_max) {
    const double dx = cargo.sph().config().spacing;
    const int bins = static_cast<int>(std::round((x_max - x_min) / dx));
    std::vector<double> top(bins, -1e300);
    for (const Vec3& p : cargo.particles().x) {
        const int b = static_cast<int>(std::floor((p.x() - x_min) / dx));
        if (b >= 0 && b < bins) top[b] = std::max(top[b], p.z());
    }
    double sx = 0, sz = 0, sxx = 0, sxz = 0;
    int n = 0;
    for (int b = 1; b + 1 < bins; ++b) {  // the wall columns carry the meniscus of the wall
        if (top[b] < -1e299) continue;
        const double x = x_min + (b + 0.5) * dx;
        sx += x, sz += top[b], sxx += x * x, sxz += x * top[b], ++n;
    }
    return (n * sxz - sx * sz) / (n * sxx - sx * sx);
}

/// Runs f with `threads` OpenMP threads, restoring the previous count afterwards.
template <class F>
auto with_threads(int threads, F&& f) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    auto result = f();
    omp_set_num_threads(before);
    return result;
}

}  // namespace cargodyn::test
