#include "cargodyn/sph/boundary_neighbors.hpp"

#include <algorithm>
#include <cmath>

namespace cargodyn::sph {

BoundaryNeighbors::BoundaryNeighbors(std::span<const Vec3> boundary, double range)
    : x_(boundary.begin(), boundary.end()), range_(range), cell_(range) {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    if (!x_.empty()) {
        lo = hi = x_[0];
        for (const Vec3& p : x_) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
    min_ = lo;
    for (int d = 0; d < 3; ++d)
        dims_[d] = std::clamp(static_cast<int>(std::floor((hi[d] - lo[d]) / cell_)) + 1, 1, 1024);
    const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];

    // static cell list (CSR over cells)
    cell_start_.assign(cells + 1, 0);
    std::vector<std::uint32_t> cell(x_.size());
    for (std::size_t b = 0; b < x_.size(); ++b) {
        const auto c = cell_of(x_[b]);
        cell[b] = static_cast<std::uint32_t>((static_cast<std::size_t>(c[2]) * dims_[1] + c[1]) *
                                                 dims_[0] +
                                             c[0]);
        ++cell_start_[cell[b] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_items_.resize(x_.size());
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t b = 0; b < x_.size(); ++b)
        cell_items_[fill[cell[b]]++] = static_cast<std::uint32_t>(b);
}

std::array<int, 3> BoundaryNeighbors::cell_of(const Vec3& p) const {
    std::array<int, 3> c;
    for (int d = 0; d < 3; ++d) {
        const double s = (p[d] - min_[d]) / cell_;
        const int k = std::isfinite(s) ? static_cast<int>(std::floor(s)) : -2;
        c[d] = k;
    }
    return c;
}

void BoundaryNeighbors::build(std::span<const Vec3> fluid) {
    const std::size_t n = fluid.size();
    offsets_.assign(n + 1, 0);
    const double range2 = range_ * range_;

    // visit the 27 cells around a fluid particle; cells outside the grid hold nothing
    auto for_each_partner = [&](std::size_t i, auto&& f) {
        if (x_.empty()) return;
        const auto c = cell_of(fluid[i]);
        for (int dz = -1; dz <= 1; ++dz) {
            const int cz = c[2] + dz;
            if (cz < 0 || cz >= dims_[2]) continue;
            for (int dy = -1; dy <= 1; ++dy) {
                const int cy = c[1] + dy;
                if (cy < 0 || cy >= dims_[1]) continue;
                for (int dx = -1; dx <= 1; ++dx) {
                    const int cx = c[0] + dx;
                    if (cx < 0 || cx >= dims_[0]) continue;
                    const std::size_t cell =
                        (static_cast<std::size_t>(cz) * dims_[1] + cy) * dims_[0] + cx;
                    for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
                        const std::uint32_t b = cell_items_[k];
                        if ((fluid[i] - x_[b]).squaredNorm() < range2) f(b);
                    }
                }
            }
        }
    };

    // pass 1 counts, pass 2 fills (sorted), as NeighborGrid::build
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t count = 0;
        for_each_partner(i, [&](std::uint32_t) { ++count; });
        offsets_[i + 1] = count;
    }
    for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
    partner_.resize(offsets_[n]);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t slot = offsets_[i];
        for_each_partner(i, [&](std::uint32_t b) { partner_[slot++] = b; });
        std::sort(partner_.begin() + offsets_[i], partner_.begin() + offsets_[i + 1]);
    }

    // transpose: fluid partners of each boundary particle, in fluid order
    reverse_offsets_.assign(x_.size() + 1, 0);
    for (std::uint32_t b : partner_) ++reverse_offsets_[b + 1];
    for (std::size_t b = 0; b < x_.size(); ++b) reverse_offsets_[b + 1] += reverse_offsets_[b];
    reverse_fluid_.resize(partner_.size());
    std::vector<std::uint32_t> fill(reverse_offsets_.begin(), reverse_offsets_.end() - 1);
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t k = offsets_[i]; k < offsets_[i + 1]; ++k)
            reverse_fluid_[fill[partner_[k]]++] = i;
}

}  // namespace cargodyn::sph
