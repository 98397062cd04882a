// Linear-algebra aliases used everywhere in cargodyn: thin names over Eigen, double precision.
// Overlaps of 1e-5 m and smaller need double precision (architecture.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cargodyn {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Standard gravity [m/s^2] (CGPM 1901).
constexpr double standard_gravity = 9.80665;

/// Skew-symmetric matrix of a, so that skew(a) * b == a.cross(b).
inline Mat3 skew(const Vec3& a) {
    Mat3 s;
    s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
    return s;
}

}  // namespace cargodyn
