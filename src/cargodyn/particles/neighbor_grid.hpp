// Uniform cell list with a Verlet skin, producing a half neighbour list (each pair once, owned by
// the lower index) in CSR form, plus its transpose in partner order.
//
// Design note: a full list (each pair twice) needs no transpose but evaluates every contact law
// twice. With the half list, SPH gathers over the list and its transpose (partner order); DEM
// (gap order) adds each partner's share at once in a fixed sequence and needs no transpose
// (DemStep). Measured in docs/benchmarks.md.
#pragma once

#include "cargodyn/core/types.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace cargodyn::particles {

class NeighborGrid {
public:
    /// The grid covers [domain_min, domain_max]; particles outside are binned in the border
    /// cells (still found, only slower). `max_radius` and `skin` set the cell edge.
    NeighborGrid(const Vec3& domain_min, const Vec3& domain_max, double max_radius, double skin);

    /// True when any particle moved more than half the skin since the last build.
    bool needs_rebuild(std::span<const Vec3> x) const;
    /// The per-particle test of needs_rebuild(), for a caller that checks inside its own loop:
    /// built_for(n) first, then moved_too_far(i, x_i) for each particle.
    bool built_for(std::size_t n) const { return x_at_build_.size() == n; }
    bool moved_too_far(std::size_t i, const Vec3& x) const {
        return (x - x_at_build_[i]).squaredNorm() > rebuild_drift2();
    }
    /// The positions the list was last built at (empty before the first build): building at them
    /// again gives the same list and the same rebuild decisions (a restored SPH state, sph::StepMemory).
    std::span<const Vec3> built_positions() const { return x_at_build_; }
    /// The squared drift since the build beyond which the list must be rebuilt: (skin / 2)^2.
    double rebuild_drift2() const { return 0.25 * skin_ * skin_; }
    /// Particle order by cell (for sort_by_cell before build): order[k] = old index.
    std::vector<std::uint32_t> cell_order(std::span<const Vec3> x) const;
    /// How the slots of a row are ordered: by partner index, or by the gap between the two
    /// surfaces at the build, so that a pair loop that knows how far the particles have moved
    /// since can stop at the first slot that cannot touch (DemStep).
    enum class SlotOrder { partner, gap };
    /// Build the half list of pairs i < j with |x_i - x_j| < r_i + r_j + skin.
    void build(std::span<const Vec3> x, std::span<const double> radius,
               SlotOrder order = SlotOrder::partner);

    /// Pair slots owned by i are [offsets()[i], offsets()[i+1]); partner()[slot] is j > i,
    /// ascending in j or, with SlotOrder::gap, in gap() (ties by j).
    std::span<const std::uint32_t> offsets() const { return offsets_; }
    std::span<const std::uint32_t> partner() const { return partner_; }
    /// With SlotOrder::partner, the transpose: the owners k < i of the slots in which i is the
    /// partner, ascending, [reverse_offsets()[i], reverse_offsets()[i+1]) into reverse_partner().
    /// With the row of i it gives i's full neighbour row. Empty with SlotOrder::gap (its one
    /// user, DemStep, needs none).
    std::span<const std::uint32_t> reverse_offsets() const { return reverse_offsets_; }
    std::span<const std::uint32_t> reverse_partner() const { return reverse_partner_; }
    /// With SlotOrder::gap: |x_i - x_j| - r_i - r_j at the build, per slot; empty otherwise.
    std::span<const double> gap() const { return gap_; }
    SlotOrder slot_order() const { return order_; }
    /// The slot of the pair (i, j), i < j, or pair_count() when it is not in the list.
    std::size_t find_slot(std::uint32_t i, std::uint32_t j) const;
    /// Owner of each slot.
    std::span<const std::uint32_t> owner() const { return owner_; }

    std::size_t pair_count() const { return partner_.size(); }
    double skin() const { return skin_; }
    double cell_size() const { return cell_size_; }
    std::size_t build_count() const { return builds_; }

private:
    std::array<int, 3> cell_of(const Vec3& p) const;
    using Axes = std::array<int, 3>;
    std::size_t cell_index(const std::array<int, 3>& c) const { return cell_index(c, axes_); }
    std::size_t cell_index(const std::array<int, 3>& c, const Axes& axes) const;
    void bin(std::span<const Vec3> x);
    /// The axes for bin(): from the one the particles span the most cells along to the fewest.
    Axes axes_for(std::span<const Vec3> x) const;
    /// Particle indices by cell (CSR: cell_start, cell_particles) with the cell index in
    /// `axes` order; true when that order is 0, 1, 2, ...
    bool sort_into_cells(std::span<const Vec3> x, const Axes& axes,
                         std::vector<std::uint32_t>& cell_start,
                         std::vector<std::uint32_t>& cell_particles) const;
    void order_rows_by_gap(std::span<const Vec3> x, std::span<const double> radius);
    void build_transpose();

    Vec3 min_;
    double cell_size_;
    double skin_;
    std::array<int, 3> dims_;
    /// Axes from the slowest-varying cell index to the fastest (bin() chooses them).
    Axes axes_{2, 1, 0};
    std::vector<std::uint32_t> cell_start_;      // CSR over cells, size cells + 1
    std::vector<std::uint32_t> cell_particles_;  // particle indices ordered by cell
    bool in_cell_order_ = false;                 // cell_particles_ is 0, 1, 2, ... (bin())
    std::vector<std::uint32_t> offsets_, partner_, owner_;
    std::vector<std::uint32_t> reverse_offsets_, reverse_partner_;
    std::vector<double> gap_;
    SlotOrder order_ = SlotOrder::partner;
    std::vector<Vec3> x_at_build_;
    std::size_t builds_ = 0;
};

/// Reference neighbour search by brute force (the oracle of the tests).
std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(
    std::span<const Vec3> x, std::span<const double> radius, double skin);

}  // namespace cargodyn::particles
