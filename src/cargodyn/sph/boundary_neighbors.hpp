// Fluid-boundary neighbour lists for boundary particles that are static in the tank frame: a
// cell list of the boundary built once, queried per fluid particle when the fluid's Verlet list
// is rebuilt, giving each fluid particle its boundary partners (CSR) and each boundary particle
// its fluid partners (the transpose). Reference: docs/models/sph.md, "Walls".
//
// Design note: putting the boundary particles into the fluid's NeighborGrid would also list every
// boundary-boundary pair (four fifths of all pairs in a thin tank, measured) and make every
// fluid-boundary pair a scattered slot; a separate list owned by the fluid particle needs no
// scatter and no boundary-boundary pairs.
#pragma once

#include "cargodyn/core/types.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace cargodyn::sph {

class BoundaryNeighbors {
public:
    /// `boundary` positions [m] (copied); pairs closer than `range` [m] are listed.
    BoundaryNeighbors(std::span<const Vec3> boundary, double range);

    /// List, for every fluid position, the boundary particles within range.
    void build(std::span<const Vec3> fluid);

    /// Boundary partners of fluid i: partner()[k] for k in [offsets()[i], offsets()[i+1]).
    std::span<const std::uint32_t> offsets() const { return offsets_; }
    std::span<const std::uint32_t> partner() const { return partner_; }
    /// Fluid partners of boundary b: reverse_fluid()[k], k in [reverse_offsets()[b], ...[b+1]).
    std::span<const std::uint32_t> reverse_offsets() const { return reverse_offsets_; }
    std::span<const std::uint32_t> reverse_fluid() const { return reverse_fluid_; }
    std::size_t pair_count() const { return partner_.size(); }

private:
    std::array<int, 3> cell_of(const Vec3& p) const;

    std::vector<Vec3> x_;
    double range_;
    Vec3 min_;
    double cell_;
    std::array<int, 3> dims_{1, 1, 1};
    std::vector<std::uint32_t> cell_start_, cell_items_;
    std::vector<std::uint32_t> offsets_, partner_, reverse_offsets_, reverse_fluid_;
};

}  // namespace cargodyn::sph
