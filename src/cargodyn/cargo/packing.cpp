#include "cargodyn/cargo/packing.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/compartment.hpp"
#include "cargodyn/geometry/mesh_contact_grid.hpp"
#include "cargodyn/geometry/point_in_mesh.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

namespace cargodyn::cargo {

namespace {

/// A uniform hash grid of sphere centres over a box: the sphere-membership query of the sampler
/// and the overlap test of the random placement.
class CentreGrid {
  public:
    CentreGrid(const Vec3& lo, const Vec3& hi, double cell) : lo_(lo), cell_(cell) {
        for (int a = 0; a < 3; ++a) n_[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / cell)));
        cells_.resize(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]);
    }
    void add(const Vec3& x, double r) {
        items_.push_back({x, r});
        cells_[index(coords(x))].push_back(static_cast<std::uint32_t>(items_.size() - 1));
    }
    /// True when p lies inside a sphere grown by `grow` [m] (reaching at most one cell).
    bool covered(const Vec3& p, double grow = 0.0) const {
        const auto c = coords(p);
        for (int k = std::max(0, c[2] - 1); k <= std::min(n_[2] - 1, c[2] + 1); ++k)
            for (int j = std::max(0, c[1] - 1); j <= std::min(n_[1] - 1, c[1] + 1); ++j)
                for (int i = std::max(0, c[0] - 1); i <= std::min(n_[0] - 1, c[0] + 1); ++i)
                    for (auto id : cells_[index({i, j, k})]) {
                        const double reach = items_[id].r + grow;
                        if ((items_[id].x - p).squaredNorm() < reach * reach) return true;
                    }
        return false;
    }

  private:
    struct Item {
        Vec3 x;
        double r;
    };
    std::array<int, 3> coords(const Vec3& p) const {
        std::array<int, 3> c;
        for (int a = 0; a < 3; ++a)
            c[a] = std::clamp(static_cast<int>(std::floor((p[a] - lo_[a]) / cell_)), 0, n_[a] - 1);
        return c;
    }
    std::size_t index(const std::array<int, 3>& c) const {
        return (static_cast<std::size_t>(c[2]) * n_[1] + c[1]) * n_[0] + c[0];
    }
    Vec3 lo_;
    double cell_;
    std::array<int, 3> n_{};
    std::vector<std::vector<std::uint32_t>> cells_;
    std::vector<Item> items_;
};

void mesh_bounds(const geometry::TriangleMesh& mesh, Vec3& lo, Vec3& hi) {
    lo = Vec3::Constant(std::numeric_limits<double>::max());
    hi = -lo;
    for (const auto& v : mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
}

/// The counter-based random numbers of the stratified sampler: cell k's offset is the same
/// whatever the order the cells are visited in (SplitMix64, Steele, Lea & Flood 2014).
double unit_random(std::uint64_t k) {
    std::uint64_t z = k + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
}

}  // namespace

PackingMeasure measure_packing(const geometry::TriangleMesh& tank, const particles::ParticleSet& set,
                               double margin, double spacing) {
    PackingMeasure out;
    if (set.size() == 0) return out;
    const double r_max = *std::max_element(set.radius.begin(), set.radius.end());
    const double r_min = *std::min_element(set.radius.begin(), set.radius.end());
    if (margin <= 0.0) margin = 4.0 * r_max;
    Vec3 lo, hi;
    mesh_bounds(tank, lo, hi);
    const Vec3 size = hi - lo;
    if (spacing <= 0.0) spacing = std::max(0.5 * r_min, std::cbrt(size.prod() / 4e6));

    // the bed's surface: the highest sphere top in each column of width one diameter
    const double column = 2.0 * r_max;
    const int nx = std::max(1, static_cast<int>(std::ceil(size.x() / column)));
    const int ny = std::max(1, static_cast<int>(std::ceil(size.y() / column)));
    std::vector<double> top(static_cast<std::size_t>(nx) * ny, -std::numeric_limits<double>::infinity());
    const auto column_of = [&](double v, double from, int n) {
        return std::clamp(static_cast<int>(std::floor((v - from) / column)), 0, n - 1);
    };
    CentreGrid centres(lo, hi, 2.0 * r_max);
    for (std::size_t k = 0; k < set.size(); ++k) {
        const Vec3& x = set.x[k];
        double& t = top[static_cast<std::size_t>(column_of(x.y(), lo.y(), ny)) * nx + column_of(x.x(), lo.x(), nx)];
        t = std::max(t, x.z() + set.radius[k]);
        centres.add(x, set.radius[k]);
    }
    // the surface a point lies under: the lowest of its column and the eight around it, so that
    // a point near a dip or the bed's edge is not counted as interior
    std::vector<double> surface(top.size());
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            double s = std::numeric_limits<double>::infinity();
            for (int b = std::max(0, j - 1); b <= std::min(ny - 1, j + 1); ++b)
                for (int a = std::max(0, i - 1); a <= std::min(nx - 1, i + 1); ++a) s = std::min(s, top[b * nx + a]);
            surface[j * nx + i] = s;
        }

    const geometry::PointInMesh interior(tank);
    const geometry::MeshContactGrid walls(tank, margin);
    const int sx = static_cast<int>(std::ceil(size.x() / spacing));
    const int sy = static_cast<int>(std::ceil(size.y() / spacing));
    const int sz = static_cast<int>(std::ceil(size.z() / spacing));
    std::size_t kept = 0, solid = 0;
    for (int k = 0; k < sz; ++k)
        for (int j = 0; j < sy; ++j)
            for (int i = 0; i < sx; ++i) {
                const std::uint64_t cell = (static_cast<std::uint64_t>(k) * sy + j) * sx + i;
                const Vec3 p = lo + spacing * Vec3(i + unit_random(3 * cell), j + unit_random(3 * cell + 1),
                                                   k + unit_random(3 * cell + 2));
                if ((p.array() > hi.array()).any()) continue;
                if (p.z() > surface[static_cast<std::size_t>(column_of(p.y(), lo.y(), ny)) * nx +
                                    column_of(p.x(), lo.x(), nx)] - margin)
                    continue;
                if (!interior.contains(p)) continue;
                geometry::WallContact c[8];
                if (walls.find_contacts(p, margin, c, 8) > 0) continue;
                ++kept;
                if (centres.covered(p)) ++solid;
            }
    out.samples = kept;
    out.sampled_volume = static_cast<double>(kept) * spacing * spacing * spacing;
    out.solid_fraction = kept > 0 ? static_cast<double>(solid) / static_cast<double>(kept) : 0.0;
    return out;
}

std::vector<std::size_t> poured_counts(const geometry::TriangleMesh& tank, const FillSpec& fill,
                                       double solid_fraction) {
    const auto parts = geometry::compartments(tank);
    const double sphere = 4.0 / 3.0 * std::numbers::pi * std::pow(fill.radius, 3);
    std::vector<std::size_t> counts;
    for (const auto& c : parts) {
        if (fill.mass) {
            counts.push_back(static_cast<std::size_t>(
                std::llround(*fill.mass / static_cast<double>(parts.size()) / (fill.density * sphere))));
            continue;
        }
        // the compartment's volume below the fill level, sampled on a fine grid of its bounds
        const auto part = geometry::extract_region(tank, c.region);
        const geometry::PointInMesh inside(part);
        const double level = c.min.z() + fill.fill_fraction.value_or(1.0) * (c.max.z() - c.min.z());
        const Vec3 size = c.max - c.min;
        const double h = std::cbrt(size.prod() / 2e6);
        std::size_t below = 0;
        for (double z = c.min.z() + 0.5 * h; z < level; z += h)
            for (double y = c.min.y() + 0.5 * h; y < c.max.y(); y += h)
                for (double x = c.min.x() + 0.5 * h; x < c.max.x(); x += h)
                    if (inside.contains(Vec3(x, y, z))) ++below;
        counts.push_back(static_cast<std::size_t>(std::llround(solid_fraction * below * h * h * h / sphere)));
    }
    return counts;
}

namespace {

/// Places up to `wanted` more spheres of `fill` at random in compartment `part`, clear of its
/// walls and of every sphere already in `set`, and returns how many it placed. It gives up
/// after a run of failed tries: the space left is then too full to take more at random.
std::size_t place_at_random(const geometry::TriangleMesh& part, const FillSpec& fill, std::size_t wanted,
                            particles::ParticleSet& set, std::mt19937_64& rng) {
    Vec3 lo, hi;
    mesh_bounds(part, lo, hi);
    const double r = fill.radius, clearance = r * (1.0 + fill.gap);
    CentreGrid taken(lo, hi, 2.0 * clearance);
    for (std::size_t k = 0; k < set.size(); ++k) taken.add(set.x[k], set.radius[k]);
    const geometry::PointInMesh interior(part);
    const geometry::MeshContactGrid walls(part, clearance);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const std::size_t patience = std::max<std::size_t>(20000, 20 * wanted);
    std::size_t placed = 0, failed = 0;
    while (placed < wanted && failed < patience) {
        const Vec3 p(lo.x() + clearance + u(rng) * (hi.x() - lo.x() - 2 * clearance),
                     lo.y() + clearance + u(rng) * (hi.y() - lo.y() - 2 * clearance),
                     lo.z() + clearance + u(rng) * (hi.z() - lo.z() - 2 * clearance));
        geometry::WallContact c[8];
        if (taken.covered(p, clearance) || !interior.contains(p) || walls.find_contacts(p, clearance, c, 8) > 0) {
            ++failed;
            continue;
        }
        set.add(p, r, fill.density);
        taken.add(p, r);
        ++placed;
        failed = 0;
    }
    return placed;
}

}  // namespace

particles::ParticleSet pour(const geometry::TriangleMesh& tank, const FillSpec& fill,
                            const std::vector<std::size_t>& counts, dem::DemConfig config, double dt,
                            const SettlingParams& settling, double friction,
                            const std::function<void(double)>& on_sample) {
    for (auto& m : config.materials) m.friction = friction;
    const int n = static_cast<int>(counts.size());
    std::vector<geometry::TriangleMesh> parts;
    for (int r = 0; r < n; ++r) parts.push_back(geometry::extract_region(tank, r));
    std::vector<std::size_t> left = counts;
    std::mt19937_64 rng(fill.seed);
    particles::ParticleSet set;
    // the room above a settled bed is refilled in rounds; when three rounds in a row each place
    // under 5 % of what is left, the bed has no room for the rest
    int stalled = 0;
    while (stalled < 3) {
        std::size_t before = 0;
        for (auto k : left) before += k;
        std::size_t placed = 0;
        for (int r = 0; r < n; ++r) {
            const std::size_t got = place_at_random(parts[r], fill, left[r], set, rng);
            left[r] -= got;
            placed += got;
        }
        ParticleCargo cargo(tank, std::move(set), config, dt);
        settle(cargo, settling, on_sample);
        set = cargo.particles();
        if (std::all_of(left.begin(), left.end(), [](std::size_t k) { return k == 0; })) return set;
        stalled = 20 * placed < before ? stalled + 1 : 0;
    }
    std::size_t missing = 0;
    for (auto k : left) missing += k;
    throw GeometryError(fmt::format(
        "the poured fill does not fit: {} of {} spheres found no room after settling in rounds "
        "(a lower solid fraction, fill fraction or mass, or a larger tank)",
        missing, [&] { std::size_t t = 0; for (auto k : counts) t += k; return t; }()));
}

PourResult pour_to_solid_fraction(const geometry::TriangleMesh& tank, const FillSpec& fill,
                                  const dem::DemConfig& config, double dt,
                                  const SettlingParams& settling, const PourSpec& spec,
                                  const std::function<void(const PourAttempt&)>& on_attempt,
                                  const std::function<void(double)>& on_sample) {
    const auto counts = poured_counts(tank, fill, spec.solid_fraction);
    PourResult best;
    double best_error = std::numeric_limits<double>::infinity();
    // one deposition; nothing when its bed is too loose to hold the spheres in the tank, which
    // the search takes as looser than wanted (a looser bed needs more room)
    const auto attempt = [&](double friction) -> std::optional<double> {
        const double done = static_cast<double>(best.attempts.size());
        const auto sample = [&](double t) {
            if (on_sample) on_sample(done + std::min(t / settling.max_time, 1.0));
        };
        particles::ParticleSet deposited;
        try {
            deposited = pour(tank, fill, counts, config, dt, settling, friction, sample);
        } catch (const GeometryError&) {
            if (friction == 0.0) throw;  // not even the densest bed fits
            best.attempts.push_back({friction, std::numeric_limits<double>::quiet_NaN()});
            if (on_attempt) on_attempt(best.attempts.back());
            return std::nullopt;
        }
        // deposit at the fill friction, then let the material's own friction take over: the
        // fresh contacts start without the tangential springs that held the loosest arches
        ParticleCargo cargo(tank, std::move(deposited), config, dt);
        settle(cargo, settling, sample);
        auto set = cargo.particles();
        const PackingMeasure measured = measure_packing(tank, set);
        if (measured.samples == 0)
            throw SimulationError(
                "the poured bed has no interior (two diameters from every wall and below its surface) to "
                "measure its solid fraction in: smaller spheres, a larger fill or no solid_fraction");
        const double phi = measured.solid_fraction;
        best.attempts.push_back({friction, phi});
        if (on_attempt) on_attempt(best.attempts.back());
        if (const double e = std::abs(phi - spec.solid_fraction); e < best_error) {
            best_error = e;
            best.particles = std::move(set);
            best.solid_fraction = phi;
            best.fill_friction = friction;
        }
        return phi;
    };
    // the solid fraction falls as the friction rises, steeply at first and flat beyond about
    // the material's own friction: bracket [0, max] and search in s = sqrt(friction / max),
    // in which the fall is nearly straight
    double s_lo = 0.0, s_hi = 1.0;
    const auto friction_at = [&](double s) { return spec.max_friction * s * s; };
    const double dense = *attempt(0.0);
    if (best_error <= spec.tolerance) return best;
    if (spec.solid_fraction > dense)
        throw SimulationError(fmt::format(
            "solid fraction {} not reached: the densest poured bed (fill friction 0) has {:.4f}",
            spec.solid_fraction, dense));
    const auto loose = attempt(spec.max_friction);
    if (best_error <= spec.tolerance) return best;
    if (loose && spec.solid_fraction < *loose)
        throw SimulationError(fmt::format(
            "solid fraction {} not reached: the loosest poured bed (fill friction {}) has {:.4f}",
            spec.solid_fraction, spec.max_friction, *loose));
    // NaN: the loose end did not fit, and bisection takes the bracket's middle
    double phi_lo = dense, phi_hi = loose.value_or(std::numeric_limits<double>::quiet_NaN());
    while (static_cast<int>(best.attempts.size()) < spec.max_attempts) {
        // regula falsi in s, kept inside the bracket's middle 60 % so that the bracket shrinks
        const double t = std::isnan(phi_hi) ? 0.5
                                            : std::clamp((phi_lo - spec.solid_fraction) / (phi_lo - phi_hi), 0.2, 0.8);
        const double s = s_lo + t * (s_hi - s_lo);
        const auto phi = attempt(friction_at(s));
        if (best_error <= spec.tolerance) return best;
        if (phi && *phi > spec.solid_fraction)
            s_lo = s, phi_lo = *phi;
        else
            s_hi = s, phi_hi = phi.value_or(std::numeric_limits<double>::quiet_NaN());
    }
    const bool some_did_not_fit = std::any_of(best.attempts.begin(), best.attempts.end(),
                                              [](const PourAttempt& a) { return std::isnan(a.solid_fraction); });
    throw SimulationError(fmt::format(
        "solid fraction {} not reached within {} in {} depositions: the closest was {:.4f} at fill "
        "friction {:.3f}{}",
        spec.solid_fraction, spec.tolerance, spec.max_attempts, best.solid_fraction, best.fill_friction,
        some_did_not_fit ? "; looser beds did not fit in the tank (the count assumes the interior's packing "
                           "all through, and the looser layers at the walls need room: a lower fill)"
                         : ""));
}

}  // namespace cargodyn::cargo
