// Axis-aligned bounding box in the mesh frame: the extent helper used by the STL reader (welding
// tolerance), the contact grid (cell layout) and the compartment query.
#pragma once

#include "cargodyn/core/types.hpp"

#include <limits>

namespace cargodyn::geometry {

/// Axis-aligned box [min, max]; empty (min > max) until a point is added.
struct BoundingBox {
    Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());   ///< lower corner [m]
    Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());  ///< upper corner [m]

    /// Grows the box to hold p.
    void extend(const Vec3& p) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    /// True until a point has been added.
    bool empty() const { return (min.array() > max.array()).any(); }
    /// Edge lengths [m]; zero for an empty box.
    Vec3 size() const { return empty() ? Vec3::Zero() : Vec3(max - min); }
    /// Length of the diagonal [m]; zero for an empty box.
    double diagonal() const { return size().norm(); }
    /// Centre of the box [m].
    Vec3 centre() const { return 0.5 * (min + max); }
    /// True when p lies in the closed box.
    bool contains(const Vec3& p) const {
        return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
    }
};

}  // namespace cargodyn::geometry
