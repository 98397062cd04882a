#include "cargodyn/particles/neighbor_grid.hpp"

#include <algorithm>
#include <cmath>

namespace cargodyn::particles {

NeighborGrid::NeighborGrid(const Vec3& domain_min, const Vec3& domain_max, double max_radius,
                           double skin)
    : min_(domain_min), cell_size_(2.0 * max_radius + skin), skin_(skin) {
    for (int d = 0; d < 3; ++d) {
        const double extent = std::max(domain_max[d] - domain_min[d], cell_size_);
        dims_[d] = std::max(1, static_cast<int>(std::floor(extent / cell_size_)));
        // avoid absurd grids for a huge domain of tiny particles
        dims_[d] = std::min(dims_[d], 1024);
    }
}

std::array<int, 3> NeighborGrid::cell_of(const Vec3& p) const {
    std::array<int, 3> c;
    for (int d = 0; d < 3; ++d) {
        const double s = (p[d] - min_[d]) / cell_size_;
        const int k = std::isfinite(s) ? static_cast<int>(std::floor(s)) : 0;
        c[d] = std::clamp(k, 0, dims_[d] - 1);
    }
    return c;
}

std::size_t NeighborGrid::cell_index(const std::array<int, 3>& c, const Axes& axes) const {
    return (static_cast<std::size_t>(c[axes[0]]) * dims_[axes[1]] + c[axes[1]]) * dims_[axes[2]] +
           c[axes[2]];
}

bool NeighborGrid::needs_rebuild(std::span<const Vec3> x) const {
    if (!built_for(x.size())) return true;
    bool moved = false;
#pragma omp parallel for reduction(|| : moved)
    for (std::size_t i = 0; i < x.size(); ++i)
        if (moved_too_far(i, x[i])) moved = true;
    return moved;
}

NeighborGrid::Axes NeighborGrid::axes_for(std::span<const Vec3> x) const {
    // the axis the particles span the most cells along varies slowest, the one they span the
    // fewest fastest: a cell's neighbours along the slow axis are then the fewest particles
    // away in the order, so the pair loops read partners that are still in cache (a bed in a
    // long tank: along its length, not its height; docs/benchmarks.md)
    std::array<int, 3> lo{dims_}, hi{-1, -1, -1};
    for (const Vec3& p : x) {
        const auto c = cell_of(p);
        for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], c[d]), hi[d] = std::max(hi[d], c[d]);
    }
    Axes axes{2, 1, 0};
    if (x.empty()) return axes;
    // stable: ties keep z slowest, x fastest
    std::stable_sort(axes.begin(), axes.end(),
                     [&](int a, int b) { return hi[a] - lo[a] > hi[b] - lo[b]; });
    return axes;
}

bool NeighborGrid::sort_into_cells(std::span<const Vec3> x, const Axes& axes,
                                   std::vector<std::uint32_t>& cell_start,
                                   std::vector<std::uint32_t>& cell_particles) const {
    const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
    std::vector<std::uint32_t> cell(x.size());
    cell_start.assign(cells + 1, 0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        cell[i] = static_cast<std::uint32_t>(cell_index(cell_of(x[i]), axes));
        ++cell_start[cell[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) cell_start[c + 1] += cell_start[c];
    cell_particles.resize(x.size());
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    bool in_order = true;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const std::uint32_t k = fill[cell[i]]++;
        cell_particles[k] = static_cast<std::uint32_t>(i);
        in_order = in_order && k == i;
    }
    return in_order;
}

void NeighborGrid::bin(std::span<const Vec3> x) {
    axes_ = axes_for(x);
    in_cell_order_ = sort_into_cells(x, axes_, cell_start_, cell_particles_);
}

std::vector<std::uint32_t> NeighborGrid::cell_order(std::span<const Vec3> x) const {
    std::vector<std::uint32_t> start, order;
    sort_into_cells(x, axes_for(x), start, order);
    return order;
}

void NeighborGrid::build(std::span<const Vec3> x, std::span<const double> radius,
                         SlotOrder order) {
    bin(x);
    order_ = order;
    const std::size_t n = x.size();
    offsets_.assign(n + 1, 0);

    // visit the cells around i and call f(j) for every j > i within range. Particles in cell
    // order (DemStep sorts them before each build) have every j > i in i's own cell or a later
    // one: the earlier 13 of the 26 neighbour cells are skipped, half the distance tests
    const bool half_stencil = in_cell_order_;
    auto for_each_partner = [&](std::size_t i, auto&& f) {
        const auto c = cell_of(x[i]);
        const std::size_t own = cell_index(c);
        for (int dz = -1; dz <= 1; ++dz) {
            const int cz = c[2] + dz;
            if (cz < 0 || cz >= dims_[2]) continue;
            for (int dy = -1; dy <= 1; ++dy) {
                const int cy = c[1] + dy;
                if (cy < 0 || cy >= dims_[1]) continue;
                for (int dx = -1; dx <= 1; ++dx) {
                    const int cx = c[0] + dx;
                    if (cx < 0 || cx >= dims_[0]) continue;
                    const std::size_t cell = cell_index({cx, cy, cz});
                    if (half_stencil && cell < own) continue;
                    for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
                        const std::uint32_t j = cell_particles_[k];
                        if (j <= i) continue;
                        const double range = radius[i] + radius[j] + skin_;
                        if ((x[i] - x[j]).squaredNorm() < range * range) f(j);
                    }
                }
            }
        }
    };

    // pass 1 counts, pass 2 fills: no locks, same result for any thread count (one pass with
    // per-chunk buffers measured level on the braking run, docs/benchmarks.md)
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t count = 0;
        for_each_partner(i, [&](std::uint32_t) { ++count; });
        offsets_[i + 1] = count;
    }
    for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
    partner_.resize(offsets_[n]);
    owner_.resize(offsets_[n]);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t slot = offsets_[i];
        for_each_partner(i, [&](std::uint32_t j) {
            owner_[slot] = static_cast<std::uint32_t>(i);
            partner_[slot++] = j;
        });
        // sorted partners make slot order independent of cell traversal details
        std::sort(partner_.begin() + offsets_[i], partner_.begin() + offsets_[i + 1]);
    }
    if (order == SlotOrder::gap) {
        order_rows_by_gap(x, radius);
        reverse_offsets_.clear(), reverse_partner_.clear();
    } else {
        gap_.clear();
        build_transpose();
    }

    x_at_build_.assign(x.begin(), x.end());
    ++builds_;
}

void NeighborGrid::order_rows_by_gap(std::span<const Vec3> x, std::span<const double> radius) {
    gap_.resize(partner_.size());
    const std::size_t n = x.size();
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t first = offsets_[i], count = offsets_[i + 1] - first;
        std::pair<double, std::uint32_t> row[64];
        std::vector<std::pair<double, std::uint32_t>> long_row;
        auto* r = count <= 64 ? row : (long_row.resize(count), long_row.data());
        for (std::uint32_t k = 0; k < count; ++k) {
            const std::uint32_t j = partner_[first + k];
            r[k] = {(x[i] - x[j]).norm() - radius[i] - radius[j], j};
        }
        // by gap, ties by partner: the same order on any machine and thread count
        std::sort(r, r + count);
        for (std::uint32_t k = 0; k < count; ++k) {
            gap_[first + k] = r[k].first;
            partner_[first + k] = r[k].second;
        }
    }
}

void NeighborGrid::build_transpose() {
    // for each particle the owners of the slots in which it is the partner; slots run in owner
    // order, so each row comes out ascending
    const std::size_t n = offsets_.size() - 1;
    reverse_offsets_.assign(n + 1, 0);
    for (std::uint32_t j : partner_) ++reverse_offsets_[j + 1];
    for (std::size_t i = 0; i < n; ++i) reverse_offsets_[i + 1] += reverse_offsets_[i];
    reverse_partner_.resize(partner_.size());
    std::vector<std::uint32_t> fill(reverse_offsets_.begin(), reverse_offsets_.end() - 1);
    for (std::uint32_t slot = 0; slot < partner_.size(); ++slot)
        reverse_partner_[fill[partner_[slot]]++] = owner_[slot];
}

std::size_t NeighborGrid::find_slot(std::uint32_t i, std::uint32_t j) const {
    const auto first = partner_.begin() + offsets_[i], last = partner_.begin() + offsets_[i + 1];
    const auto it = order_ == SlotOrder::partner ? std::lower_bound(first, last, j)
                                                 : std::find(first, last, j);
    return it != last && *it == j ? static_cast<std::size_t>(it - partner_.begin())
                                  : partner_.size();
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(
    std::span<const Vec3> x, std::span<const double> radius, double skin) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::uint32_t i = 0; i < x.size(); ++i)
        for (std::uint32_t j = i + 1; j < x.size(); ++j) {
            const double range = radius[i] + radius[j] + skin;
            if ((x[i] - x[j]).squaredNorm() < range * range) pairs.emplace_back(i, j);
        }
    return pairs;
}

}  // namespace cargodyn::particles
