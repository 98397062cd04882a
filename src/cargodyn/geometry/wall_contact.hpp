// One sphere-wall contact as the wall query reports it: what dem/ and sph/ turn into a
// ContactPoint. Reference: docs/models/tank_geometry.md (contact rule, feature ids).
#pragma once

#include "cargodyn/core/types.hpp"

#include <cstdint>

namespace cargodyn::geometry {

/// Kind of mesh feature that carries a contact.
enum class FeatureKind : std::uint8_t { face, edge, vertex };

/// Contact of a sphere with a tank wall, in the mesh (tank) frame.
struct WallContact {
    Vec3 point;             ///< contact point on the wall [m, mesh frame]
    Vec3 normal;            ///< unit vector from the wall towards the sphere centre: the direction
                            ///< the wall pushes the sphere [-]; for a centre that has crossed
                            ///< behind the wall it points from the centre back through the wall
    double overlap;         ///< radius - distance, > 0 [m]; radius + distance for a centre that
                            ///< has crossed behind the wall
    std::uint32_t feature;  ///< id of the face, edge or vertex carrying the contact, stable for
                            ///< the life of the grid (key of the tangential history)
};

}  // namespace cargodyn::geometry
