// MeshContactGrid: topology (shared edge and vertex ids, pseudo-normals), the hash grid, and the
// query with its one-contact-per-local-minimum rule. References: Ericson 2005, 5.1.5; Baerentzen
// & Aanaes 2005 (angle-weighted pseudo-normals); docs/models/tank_geometry.md.
#include "cargodyn/geometry/mesh_contact_grid.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/closest_point.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace cargodyn::geometry {
namespace {

constexpr std::uint64_t empty_slot = ~std::uint64_t{0};
/// Largest number of distinct local minima kept per query before the shallowest are dropped.
constexpr int max_candidates = 32;
/// Relative tolerance of the local-minimum test: a neighbour must be closer by more than this
/// angle [rad] so that coplanar ties (centre exactly above an edge) keep their contact.
constexpr double angle_tolerance = 1e-9;

struct EdgeKey {
    std::uint32_t first, second;
    int region;
    bool operator==(const EdgeKey&) const = default;
};
struct EdgeKeyHash {
    std::size_t operator()(const EdgeKey& k) const {
        std::uint64_t h =
            (static_cast<std::uint64_t>(k.first) << 32 | k.second) * 0x9E3779B97F4A7C15ull;
        return static_cast<std::size_t>(
            h ^ (static_cast<std::uint64_t>(k.region) * 0xC2B2AE3D27D4EB4Full));
    }
};

std::uint64_t slot_hash(std::uint64_t key, int bits) {
    return (key * 0x9E3779B97F4A7C15ull) >> (64 - bits);
}

/// Preference when two contacts coincide: face, then edge, then vertex.
int rank(FeatureKind kind) { return static_cast<int>(kind); }

/// CSR from (bucket, item) counts.
void fill_csr(std::size_t buckets,
              const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
              std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& items) {
    start.assign(buckets + 1, 0);
    for (const auto& [bucket, item] : pairs) ++start[bucket + 1];
    for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    items.resize(pairs.size());
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (const auto& [bucket, item] : pairs) items[next[bucket]++] = item;
}

}  // namespace

struct MeshContactGrid::Candidate {
    Vec3 point;              ///< closest point on the triangle [m]
    double distance;         ///< |centre - point| [m]
    std::uint32_t feature;   ///< global feature id
    std::uint32_t triangle;  ///< triangle that reported it
    TriangleFeature local;   ///< feature within that triangle
    FeatureKind kind;
    int region;
};

MeshContactGrid::MeshContactGrid(const TriangleMesh& mesh, double max_sphere_radius)
    : max_radius_(max_sphere_radius) {
    if (!(max_sphere_radius > 0.0) || !std::isfinite(max_sphere_radius))
        throw GeometryError(
            fmt::format("MeshContactGrid: max_sphere_radius must be positive and finite, got {} m",
                        max_sphere_radius));
    if (mesh.triangles.empty()) throw GeometryError("MeshContactGrid: the mesh has no triangles");
    if (!mesh.region.empty() && mesh.region.size() != mesh.triangles.size())
        throw GeometryError("MeshContactGrid: region must be empty or hold one entry per triangle");
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (auto v : mesh.triangles[t])
            if (v >= mesh.vertices.size() || !mesh.vertices[v].allFinite())
                throw GeometryError(fmt::format(
                    "MeshContactGrid: triangle {} refers to a missing or non-finite vertex {}", t,
                    v));
        const Vec3 n = area_normal(mesh, t);
        const auto& tri = mesh.triangles[t];
        const double longest =
            std::max({(mesh.vertices[tri[1]] - mesh.vertices[tri[0]]).squaredNorm(),
                      (mesh.vertices[tri[2]] - mesh.vertices[tri[1]]).squaredNorm(),
                      (mesh.vertices[tri[0]] - mesh.vertices[tri[2]]).squaredNorm()});
        if (!(n.norm() > 1e-12 * longest))
            throw GeometryError(fmt::format("MeshContactGrid: triangle {} is degenerate", t));
    }
    if (mesh.triangles.size() >= (1u << 30))
        throw GeometryError("MeshContactGrid: too many triangles for 32-bit feature ids");
    build_topology(mesh);
    build_grid(mesh);
}

void MeshContactGrid::build_topology(const TriangleMesh& mesh) {
    const std::size_t n = mesh.triangles.size();
    triangles_.resize(n);

    // edges and vertices are shared only within a region, so each compartment is its own surface
    std::unordered_map<EdgeKey, std::uint32_t, EdgeKeyHash> edge_index;
    std::unordered_map<std::uint64_t, std::uint32_t> vertex_index;
    edge_index.reserve(3 * n / 2 + 1);
    vertex_index.reserve(n);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edge_pairs, vertex_pairs;
    edge_pairs.reserve(3 * n);
    vertex_pairs.reserve(3 * n);

    for (std::size_t t = 0; t < n; ++t) {
        const auto& tri = mesh.triangles[t];
        Triangle& T = triangles_[t];
        T.region = region_of(mesh, t);
        T.a = mesh.vertices[tri[0]];
        T.b = mesh.vertices[tri[1]];
        T.c = mesh.vertices[tri[2]];
        T.normal = (T.b - T.a).cross(T.c - T.a).normalized();
        const Vec3 corner[3] = {T.a, T.b, T.c};
        for (int k = 0; k < 3; ++k) {
            T.edge_inward[k] = T.normal.cross(corner[(k + 1) % 3] - corner[k]).normalized();

            const std::uint64_t vkey =
                static_cast<std::uint64_t>(tri[k]) << 32 | static_cast<std::uint32_t>(T.region);
            const auto [vit, vnew] =
                vertex_index.try_emplace(vkey, static_cast<std::uint32_t>(vertices_.size()));
            if (vnew) vertices_.push_back(mesh.vertices[tri[k]]);
            T.vertex[k] = vit->second;
            vertex_pairs.emplace_back(T.vertex[k], static_cast<std::uint32_t>(3 * t + k));

            const std::uint32_t i = tri[k], j = tri[(k + 1) % 3];
            const EdgeKey ekey{std::min(i, j), std::max(i, j), T.region};
            const auto [eit, enew] =
                edge_index.try_emplace(ekey, static_cast<std::uint32_t>(edge_index.size()));
            T.edge[k] = eit->second;
            edge_pairs.emplace_back(T.edge[k], static_cast<std::uint32_t>(3 * t + k));
        }
    }
    fill_csr(edge_index.size(), edge_pairs, edge_start_, edge_incident_);
    fill_csr(vertices_.size(), vertex_pairs, vertex_start_, vertex_incident_);

    // pseudo-normals, Baerentzen & Aanaes 2005: edge = sum of the incident face normals (each
    // weighted pi), vertex = sum of face normals weighted by the incident angle
    edge_pseudo_normal_.assign(edge_index.size(), Vec3::Zero());
    for (std::size_t e = 0; e < edge_index.size(); ++e) {
        for (std::uint32_t k = edge_start_[e]; k < edge_start_[e + 1]; ++k)
            edge_pseudo_normal_[e] += triangles_[edge_incident_[k] / 3].normal;
        edge_pseudo_normal_[e].normalize();
    }
    vertex_pseudo_normal_.assign(vertices_.size(), Vec3::Zero());
    for (std::size_t v = 0; v < vertices_.size(); ++v) {
        for (std::uint32_t k = vertex_start_[v]; k < vertex_start_[v + 1]; ++k) {
            const Triangle& T = triangles_[vertex_incident_[k] / 3];
            const int corner = static_cast<int>(vertex_incident_[k] % 3);
            const Vec3 p[3] = {T.a, T.b, T.c};
            const Vec3 u = (p[(corner + 1) % 3] - p[corner]).normalized();
            const Vec3 w = (p[(corner + 2) % 3] - p[corner]).normalized();
            const double angle = std::acos(std::clamp(u.dot(w), -1.0, 1.0));
            vertex_pseudo_normal_[v] += angle * T.normal;
        }
        vertex_pseudo_normal_[v].normalize();
    }
}

void MeshContactGrid::build_grid(const TriangleMesh& mesh) {
    const BoundingBox box = bounding_box(mesh);
    const double diagonal = box.diagonal();
    merge_distance_ = 1e-9 * diagonal;
    cell_ = std::max(2.0 * max_radius_, diagonal / 512.0);
    const double reach = max_radius_ + 0.5 * std::sqrt(3.0) * cell_;

    // one empty cell of margin beyond the reach on every side
    origin_ = box.min - Vec3::Constant(reach + cell_);
    for (int axis = 0; axis < 3; ++axis)
        cells_per_axis_[axis] =
            static_cast<std::int64_t>((box.max[axis] + reach + cell_ - origin_[axis]) / cell_) + 1;
    auto key_of = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
        return static_cast<std::uint64_t>(i + cells_per_axis_[0] * (j + cells_per_axis_[1] * k));
    };

    // (cell, triangle) for every cell whose centre is within reach of the triangle
    std::vector<std::pair<std::uint64_t, std::uint32_t>> pairs;
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
        const Triangle& T = triangles_[t];
        const Vec3 lo = T.a.cwiseMin(T.b).cwiseMin(T.c) - Vec3::Constant(reach);
        const Vec3 hi = T.a.cwiseMax(T.b).cwiseMax(T.c) + Vec3::Constant(reach);
        std::int64_t first[3], last[3];
        for (int axis = 0; axis < 3; ++axis) {
            first[axis] = static_cast<std::int64_t>(std::floor((lo[axis] - origin_[axis]) / cell_));
            last[axis] = static_cast<std::int64_t>(std::floor((hi[axis] - origin_[axis]) / cell_));
        }
        for (std::int64_t k = first[2]; k <= last[2]; ++k)
            for (std::int64_t j = first[1]; j <= last[1]; ++j)
                for (std::int64_t i = first[0]; i <= last[0]; ++i) {
                    const Vec3 centre = origin_ + cell_ * Vec3(i + 0.5, j + 0.5, k + 0.5);
                    const Vec3 q = closest_point_on_triangle(centre, T.a, T.b, T.c).point;
                    if ((q - centre).squaredNorm() <= reach * reach)
                        pairs.emplace_back(key_of(i, j, k), static_cast<std::uint32_t>(t));
                }
    }
    std::sort(pairs.begin(), pairs.end());

    std::size_t occupied = 0;
    for (std::size_t n = 0; n < pairs.size(); ++n)
        if (n == 0 || pairs[n].first != pairs[n - 1].first) ++occupied;
    int bits = 4;
    while ((std::size_t{1} << bits) < 2 * occupied) ++bits;
    hash_bits_ = bits;
    const std::size_t capacity = std::size_t{1} << bits;
    slot_key_.assign(capacity, empty_slot);
    slot_start_.assign(capacity, 0);
    slot_count_.assign(capacity, 0);
    cell_items_.resize(pairs.size());
    for (std::size_t n = 0; n < pairs.size(); ++n) cell_items_[n] = pairs[n].second;

    for (std::size_t n = 0; n < pairs.size();) {
        std::size_t end = n;
        while (end < pairs.size() && pairs[end].first == pairs[n].first) ++end;
        std::uint64_t slot = slot_hash(pairs[n].first, bits);
        while (slot_key_[slot] != empty_slot) slot = (slot + 1) & (capacity - 1);
        slot_key_[slot] = pairs[n].first;
        slot_start_[slot] = static_cast<std::uint32_t>(n);
        slot_count_[slot] = static_cast<std::uint32_t>(end - n);
        n = end;
    }
}

std::int64_t MeshContactGrid::find_cell(const Vec3& p) const {
    std::int64_t index[3];
    for (int axis = 0; axis < 3; ++axis) {
        const double f = std::floor((p[axis] - origin_[axis]) / cell_);
        if (!(f >= 0.0) || f >= static_cast<double>(cells_per_axis_[axis])) return -1;
        index[axis] = static_cast<std::int64_t>(f);
    }
    const auto key = static_cast<std::uint64_t>(
        index[0] + cells_per_axis_[0] * (index[1] + cells_per_axis_[1] * index[2]));
    const std::size_t mask = slot_key_.size() - 1;
    for (std::uint64_t slot = slot_hash(key, hash_bits_);; slot = (slot + 1) & mask) {
        if (slot_key_[slot] == key) return static_cast<std::int64_t>(slot);
        if (slot_key_[slot] == empty_slot) return -1;
    }
}

bool MeshContactGrid::is_local_minimum(const Candidate& c, const Vec3& centre) const {
    const Vec3 d = centre - c.point;
    const double length = d.norm();
    if (length <= merge_distance_) return true;
    const double tolerance = angle_tolerance * length;
    const Triangle& T = triangles_[c.triangle];
    const int local = local_index(c.local);

    if (c.kind == FeatureKind::edge) {
        // a neighbour across the edge is closer iff the centre lies over it: d . m > 0
        const std::uint32_t e = T.edge[local];
        for (std::uint32_t k = edge_start_[e]; k < edge_start_[e + 1]; ++k) {
            const Triangle& N = triangles_[edge_incident_[k] / 3];
            if (d.dot(N.edge_inward[edge_incident_[k] % 3]) > tolerance) return false;
        }
        return true;
    }

    // vertex: a neighbour is closer unless the centre is in its vertex region at v (Ericson's
    // first test, (p - v) . (b - v) <= 0 and (p - v) . (c - v) <= 0)
    const std::uint32_t v = T.vertex[local];
    const Vec3& position = vertices_[v];
    for (std::uint32_t k = vertex_start_[v]; k < vertex_start_[v + 1]; ++k) {
        const Triangle& N = triangles_[vertex_incident_[k] / 3];
        const int corner = static_cast<int>(vertex_incident_[k] % 3);
        const Vec3* p[3] = {&N.a, &N.b, &N.c};
        for (int other : {(corner + 1) % 3, (corner + 2) % 3}) {
            const Vec3 along = *p[other] - position;
            if (d.dot(along) > tolerance * along.norm()) return false;
        }
    }
    return true;
}

void MeshContactGrid::snap_to_face(Candidate& c, const Vec3& centre) const {
    // an edge or vertex point at the foot of an incident face's normal is a tie on a flat
    // wall: report the lowest such face, so a flat wall always carries a face contact
    const Triangle& T = triangles_[c.triangle];
    const int local = local_index(c.local);
    const bool edge = c.kind == FeatureKind::edge;
    const std::uint32_t index = edge ? T.edge[local] : T.vertex[local];
    // a centre on the wall has no direction of its own: use the feature's pseudo-normal
    const Vec3 d = c.distance > merge_distance_
                       ? Vec3(centre - c.point)
                       : Vec3(edge ? edge_pseudo_normal_[index] : vertex_pseudo_normal_[index]);
    const double limit = angle_tolerance * d.norm();
    const std::vector<std::uint32_t>& start = edge ? edge_start_ : vertex_start_;
    const std::vector<std::uint32_t>& incident = edge ? edge_incident_ : vertex_incident_;
    std::uint32_t best = UINT32_MAX;
    for (std::uint32_t k = start[index]; k < start[index + 1]; ++k) {
        const std::uint32_t t = incident[k] / 3;
        if (t < best && d.cross(triangles_[t].normal).norm() <= limit) best = t;
    }
    if (best == UINT32_MAX) return;
    c.kind = FeatureKind::face;
    c.feature = best;
    c.triangle = best;
}

int MeshContactGrid::find_contacts(const Vec3& centre, double radius, WallContact* out,
                                   int max_out) const {
    if (max_out <= 0 || !(radius > 0.0) || !centre.allFinite()) return 0;
    const std::int64_t slot = find_cell(centre);
    if (slot < 0) return 0;
    const std::uint32_t* items = cell_items_.data() + slot_start_[slot];
    return contacts_among(centre, radius, items, items + slot_count_[slot], out, max_out);
}

int MeshContactGrid::find_contacts(const Vec3& centre, double radius,
                                   std::span<const std::uint32_t> triangles, WallContact* out,
                                   int max_out) const {
    if (max_out <= 0 || !(radius > 0.0) || !centre.allFinite() || triangles.empty()) return 0;
    return contacts_among(centre, radius, triangles.data(), triangles.data() + triangles.size(),
                          out, max_out);
}

int MeshContactGrid::near_triangles(const Vec3& centre, double reach, std::uint32_t* out,
                                    int max_out) const {
    if (!(reach > 0.0) || !centre.allFinite()) return 0;
    const std::int64_t slot = find_cell(centre);
    if (slot < 0) return 0;

    // the cell lists every triangle within max_sphere_radius of any point in it, by index
    int found = 0;
    const std::uint32_t begin = slot_start_[slot];
    for (std::uint32_t item = begin; item < begin + slot_count_[slot]; ++item) {
        const Triangle& T = triangles_[cell_items_[item]];
        const Vec3 q = closest_point_on_triangle(centre, T.a, T.b, T.c).point;
        if ((centre - q).squaredNorm() >= reach * reach) continue;
        if (found < max_out) out[found] = cell_items_[item];
        ++found;
    }
    return found;
}

int MeshContactGrid::contacts_among(const Vec3& centre, double radius, const std::uint32_t* first,
                                    const std::uint32_t* last, WallContact* out,
                                    int max_out) const {
    const std::uint32_t face_count = static_cast<std::uint32_t>(triangles_.size());
    const std::uint32_t edge_count = static_cast<std::uint32_t>(edge_pseudo_normal_.size());
    const double radius2 = radius * radius;
    Candidate kept[max_candidates];
    int n = 0;

    for (const std::uint32_t* item = first; item != last; ++item) {
        const std::uint32_t t = *item;
        const Triangle& T = triangles_[t];

        // plane distance rejects most triangles before the closest-point computation
        const double plane = T.normal.dot(centre - T.a);
        if (plane >= radius || plane <= -radius) continue;
        const ClosestPoint closest = closest_point_on_triangle(centre, T.a, T.b, T.c);
        const double distance2 = (centre - closest.point).squaredNorm();
        if (distance2 >= radius2) continue;

        Candidate c{closest.point,   std::sqrt(distance2), t,       t,
                    closest.feature, FeatureKind::face,    T.region};
        if (is_edge(closest.feature)) {
            c.kind = FeatureKind::edge;
            c.feature = face_count + T.edge[local_index(closest.feature)];
        } else if (is_vertex(closest.feature)) {
            c.kind = FeatureKind::vertex;
            c.feature = face_count + edge_count + T.vertex[local_index(closest.feature)];
        }
        if (c.kind != FeatureKind::face) {
            if (!is_local_minimum(c, centre)) continue;
            snap_to_face(c, centre);
        }

        // one contact per feature, and one per point (ties at shared edges), within a region
        bool merged = false;
        for (int s = 0; s < n && !merged; ++s) {
            if (kept[s].region != c.region) continue;
            if (kept[s].feature == c.feature) {
                merged = true;
            } else if ((kept[s].point - c.point).norm() <= merge_distance_) {
                merged = true;
                if (std::make_pair(rank(c.kind), c.feature) <
                    std::make_pair(rank(kept[s].kind), kept[s].feature))
                    kept[s] = c;
            }
        }
        if (merged) continue;
        if (n < max_candidates) {
            kept[n++] = c;
        } else {
            // full: replace the farthest if this one is nearer
            int farthest = 0;
            for (int s = 1; s < n; ++s)
                if (kept[s].distance > kept[farthest].distance) farthest = s;
            if (c.distance < kept[farthest].distance) kept[farthest] = c;
        }
    }
    if (n == 0) return 0;

    // side of each contact from its feature's pseudo-normal (outward): inside when d . n <= 0
    bool outside[max_candidates];
    for (int s = 0; s < n; ++s) {
        const Candidate& c = kept[s];
        const Vec3 pseudo = c.kind == FeatureKind::face ? triangles_[c.triangle].normal
                            : c.kind == FeatureKind::edge
                                ? edge_pseudo_normal_[c.feature - face_count]
                                : vertex_pseudo_normal_[c.feature - face_count - edge_count];
        outside[s] = c.distance > merge_distance_ && (centre - c.point).dot(pseudo) > 0.0;
    }

    // home region: nearest region whose nearest contact has the centre inside, else the region
    // of the nearest contact
    int home_inside = -1, home_any = 0;
    for (int s = 0; s < n; ++s) {
        if (kept[s].distance < kept[home_any].distance) home_any = s;
        bool nearest_of_region = true;
        for (int o = 0; o < n && nearest_of_region; ++o)
            if (o != s && kept[o].region == kept[s].region &&
                (kept[o].distance < kept[s].distance ||
                 (kept[o].distance == kept[s].distance && o < s)))
                nearest_of_region = false;
        if (nearest_of_region && !outside[s] &&
            (home_inside < 0 || kept[s].distance < kept[home_inside].distance))
            home_inside = s;
    }
    const int home = kept[home_inside >= 0 ? home_inside : home_any].region;

    // contacts of the home region, deepest first (insertion sort: n is small)
    int written = 0;
    for (int s = 0; s < n; ++s) {
        const Candidate& c = kept[s];
        if (c.region != home) continue;
        WallContact contact;
        contact.point = c.point;
        contact.feature = c.feature;
        if (c.distance <= merge_distance_) {
            // centre on the wall: push along the inward pseudo-normal
            const Vec3 pseudo = c.kind == FeatureKind::face ? triangles_[c.triangle].normal
                                : c.kind == FeatureKind::edge
                                    ? edge_pseudo_normal_[c.feature - face_count]
                                    : vertex_pseudo_normal_[c.feature - face_count - edge_count];
            contact.normal = -pseudo;
            contact.overlap = radius - c.distance;
        } else {
            // a face pushes along its inward normal on either side (exact, no round-off of a
            // short distance); an edge or vertex along the line to the centre, flipped behind
            const Vec3 towards_centre = (centre - c.point) / c.distance;
            contact.normal = c.kind == FeatureKind::face ? Vec3(-triangles_[c.triangle].normal)
                             : outside[s]                ? Vec3(-towards_centre)
                                                         : towards_centre;
            contact.overlap = outside[s] ? radius + c.distance : radius - c.distance;
        }
        int position = std::min(written, max_out);
        while (position > 0 && out[position - 1].overlap < contact.overlap) {
            if (position < max_out) out[position] = out[position - 1];
            --position;
        }
        if (position < max_out) {
            out[position] = contact;
            written = std::min(written + 1, max_out);
        }
    }
    return written;
}

FeatureKind MeshContactGrid::feature_kind(std::uint32_t feature) const {
    const auto faces = static_cast<std::uint32_t>(triangles_.size());
    if (feature < faces) return FeatureKind::face;
    if (feature < faces + edge_pseudo_normal_.size()) return FeatureKind::edge;
    return FeatureKind::vertex;
}

std::uint32_t MeshContactGrid::feature_count() const {
    return static_cast<std::uint32_t>(triangles_.size() + edge_pseudo_normal_.size() +
                                      vertices_.size());
}

}  // namespace cargodyn::geometry
