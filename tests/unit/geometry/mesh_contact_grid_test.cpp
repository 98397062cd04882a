// MeshContactGrid against an independent brute-force oracle, and the one-contact rule on flat
// walls, corners, ridges and baffles. Reference: docs/models/tank_geometry.md (contact rule);
// Ericson 2005, 5.1.5; Baerentzen & Aanaes 2005. Tolerances are round-off of unit-size
// coordinates (1e-12) unless stated.
#include "cargodyn/geometry/mesh_contact_grid.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/geometry/closest_point.hpp"
#include "cargodyn/geometry/tank_builders.hpp"

#include <gtest/gtest.h>

#include "unit/geometry/mesh_fixtures.hpp"
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <tuple>

namespace cargodyn::geometry {
namespace {

constexpr double tolerance = 1e-12;
constexpr int max_out = 16;

std::vector<WallContact> contacts_of(const MeshContactGrid& grid, const Vec3& centre,
                                     double radius) {
    WallContact out[max_out];
    const int n = grid.find_contacts(centre, radius, out, max_out);
    return {out, out + n};
}

struct OracleContact {
    Vec3 point;
    Vec3 normal;
    double overlap;
    FeatureKind kind;
};

/// Brute force over all triangles with the same rule, written independently of the grid:
/// distances to neighbouring triangles (not edge normals) decide local minima, features are
/// keyed by their mesh vertices, pseudo-normals are recomputed from the mesh.
std::vector<OracleContact> brute_force_contacts(const TriangleMesh& mesh, const Vec3& centre,
                                                double radius) {
    const double merge = 1e-9 * bounding_box(mesh).diagonal();
    auto corner = [&](std::size_t t, int k) { return mesh.vertices[mesh.triangles[t][k]]; };
    auto distance_to = [&](std::size_t t) {
        return (centre -
                closest_point_on_triangle(centre, corner(t, 0), corner(t, 1), corner(t, 2)).point)
            .norm();
    };
    auto has_vertex = [&](std::size_t t, std::uint32_t v) {
        const auto& tri = mesh.triangles[t];
        return tri[0] == v || tri[1] == v || tri[2] == v;
    };
    auto unit_normal = [&](std::size_t t) {
        return Vec3((corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0)).normalized());
    };

    struct Found {
        OracleContact contact;
        double distance;
        int region;
        bool outside;
        std::tuple<int, std::uint32_t, std::uint32_t> key;
    };
    std::vector<Found> found;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const ClosestPoint cp =
            closest_point_on_triangle(centre, corner(t, 0), corner(t, 1), corner(t, 2));
        const double d = (centre - cp.point).norm();
        if (d >= radius) continue;
        const int region = region_of(mesh, t);
        const int k = local_index(cp.feature);
        std::vector<std::uint32_t> feature_vertices;
        FeatureKind kind = FeatureKind::face;
        if (is_edge(cp.feature)) {
            kind = FeatureKind::edge;
            feature_vertices = {mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]};
        } else if (is_vertex(cp.feature)) {
            kind = FeatureKind::vertex;
            feature_vertices = {mesh.triangles[t][k]};
        }

        // local minimum: no triangle of the region holding the feature is nearer; pseudo-normal
        Vec3 pseudo = Vec3::Zero();
        bool minimum = true;
        if (kind == FeatureKind::face) pseudo = unit_normal(t);
        for (std::size_t o = 0; o < mesh.triangles.size() && kind != FeatureKind::face; ++o) {
            if (region_of(mesh, o) != region) continue;
            bool holds = true;
            for (auto v : feature_vertices) holds = holds && has_vertex(o, v);
            if (!holds) continue;
            if (distance_to(o) < d - 1e-14 * (1.0 + d)) minimum = false;
            double weight = 1.0;
            if (kind == FeatureKind::vertex) {
                int c = 0;
                while (mesh.triangles[o][c] != feature_vertices[0]) ++c;
                const Vec3 u = (corner(o, (c + 1) % 3) - corner(o, c)).normalized();
                const Vec3 w = (corner(o, (c + 2) % 3) - corner(o, c)).normalized();
                weight = std::acos(std::clamp(u.dot(w), -1.0, 1.0));
            }
            pseudo += weight * unit_normal(o);
        }
        if (!minimum) continue;
        pseudo.normalize();

        std::tuple<int, std::uint32_t, std::uint32_t> key;
        if (kind == FeatureKind::face)
            key = {0, static_cast<std::uint32_t>(t), region};
        else if (kind == FeatureKind::edge)
            key = {1, std::min(feature_vertices[0], feature_vertices[1]) * 100000u + region,
                   std::max(feature_vertices[0], feature_vertices[1])};
        else
            key = {2, feature_vertices[0], region};

        bool duplicate = false;
        for (const Found& f : found)
            if (f.region == region &&
                (f.key == key || (f.contact.point - cp.point).norm() <= merge))
                duplicate = true;
        if (duplicate) continue;

        const bool outside = d > merge && (centre - cp.point).dot(pseudo) > 0.0;
        OracleContact c;
        c.point = cp.point;
        c.kind = kind;
        if (d <= merge) {
            c.normal = -pseudo;
            c.overlap = radius - d;
        } else if (outside) {
            c.normal = (cp.point - centre) / d;
            c.overlap = radius + d;
        } else {
            c.normal = (centre - cp.point) / d;
            c.overlap = radius - d;
        }
        found.push_back({c, d, region, outside, key});
    }
    if (found.empty()) return {};

    // home region: nearest region whose own nearest contact is inside, else nearest contact's
    std::map<int, const Found*> nearest;
    for (const Found& f : found)
        if (!nearest.count(f.region) || f.distance < nearest[f.region]->distance)
            nearest[f.region] = &f;
    const Found* home = nullptr;
    for (const auto& [region, f] : nearest)
        if (!f->outside && (!home || f->distance < home->distance)) home = f;
    if (!home)
        for (const auto& [region, f] : nearest)
            if (!home || f->distance < home->distance) home = f;

    std::vector<OracleContact> out;
    for (const Found& f : found)
        if (f.region == home->region) out.push_back(f.contact);
    return out;
}

bool point_less(const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

/// Compares grid and oracle contacts; returns the number of contacts checked.
int expect_same_contacts(const MeshContactGrid& grid, const TriangleMesh& mesh, const Vec3& centre,
                         double radius) {
    std::vector<WallContact> got = contacts_of(grid, centre, radius);
    std::vector<OracleContact> want = brute_force_contacts(mesh, centre, radius);
    std::sort(got.begin(), got.end(),
              [](auto& a, auto& b) { return point_less(a.point, b.point); });
    std::sort(want.begin(), want.end(),
              [](auto& a, auto& b) { return point_less(a.point, b.point); });
    EXPECT_EQ(got.size(), want.size()) << "centre " << centre.transpose() << " radius " << radius;
    if (got.size() != want.size()) return 0;
    std::set<std::uint32_t> features;
    for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_LT((got[i].point - want[i].point).norm(), tolerance) << centre.transpose();
        EXPECT_LT((got[i].normal - want[i].normal).norm(), 1e-9) << centre.transpose();
        EXPECT_NEAR(got[i].overlap, want[i].overlap, tolerance) << centre.transpose();
        EXPECT_EQ(grid.feature_kind(got[i].feature), want[i].kind) << centre.transpose();
        EXPECT_GT(got[i].overlap, 0.0);
        features.insert(got[i].feature);
    }
    EXPECT_EQ(features.size(), got.size()) << "one contact per feature";
    return static_cast<int>(got.size());
}

void run_random_spheres(const TriangleMesh& mesh, double max_radius, int spheres, unsigned seed,
                        int expected_multi_contacts) {
    const MeshContactGrid grid(mesh, max_radius);
    const BoundingBox box = bounding_box(mesh);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int with_contact = 0, with_several = 0;
    for (int s = 0; s < spheres; ++s) {
        Vec3 centre;
        for (int a = 0; a < 3; ++a)
            centre[a] =
                box.min[a] - 0.5 * max_radius + unit(rng) * (box.max[a] - box.min[a] + max_radius);
        const double radius = max_radius * (0.3 + 0.7 * unit(rng));
        const int n = expect_same_contacts(grid, mesh, centre, radius);
        with_contact += n > 0;
        with_several += n > 1;
    }
    // the sample must exercise contacts and multiple contacts, or the test proves nothing
    EXPECT_GT(with_contact, spheres / 10);
    EXPECT_GE(with_several, expected_multi_contacts);
}

TEST(MeshContactGrid, MatchesBruteForceInFineBoxesWithBaffleGap) {
    // two unit boxes (5 x 5 quads a face, random diagonals) 0.03 m apart, r_max = 0.15 m:
    // spheres see both compartments' baffle faces at once
    TriangleMesh mesh = test::make_fine_box(Vec3(0, 0, 0), Vec3(1, 1, 1), 5, 11, 0);
    merge(mesh, test::make_fine_box(Vec3(1.03, 0, 0), Vec3(2.03, 1, 1), 5, 12, 1));
    run_random_spheres(mesh, 0.15, 4000, 1, 100);
}

TEST(MeshContactGrid, MatchesBruteForceInCylinderTank) {
    const TriangleMesh mesh = make_cylinder_tank(0.5, 3.0, 3, 0.02, 24);
    run_random_spheres(mesh, 0.1, 4000, 2, 100);
}

TEST(MeshContactGrid, MatchesBruteForceInLPrism) {
    const TriangleMesh mesh = test::make_l_prism(1.0);
    run_random_spheres(mesh, 0.2, 4000, 3, 100);
}

TEST(MeshContactGrid, GivesOneContactOnAFlatWallNearSharedEdgesAndVertices) {
    // bottom wall z = 0 of a unit box, 8 x 8 quads with random diagonals: centres exactly above
    // vertices, edge midpoints, quad centres (on diagonals) and random points, at heights in
    // front of, on and behind the wall. Reference: a plane gives one contact at the foot of the
    // perpendicular, normal +z, overlap r - h.
    const TriangleMesh mesh = test::make_fine_box(Vec3::Zero(), Vec3::Ones(), 8, 5);
    constexpr double radius = 0.05;
    const MeshContactGrid grid(mesh, radius);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> jitter(0.0, 1.0);
    std::vector<std::pair<double, double>> spots;
    for (int i = 1; i < 8; ++i)
        for (int j = 1; j < 8; ++j) {
            spots.emplace_back(i / 8.0, j / 8.0);
            spots.emplace_back((i + 0.5) / 8.0, j / 8.0);
            spots.emplace_back(i / 8.0, (j + 0.5) / 8.0);
            spots.emplace_back((i + 0.5) / 8.0, (j + 0.5) / 8.0);
            spots.emplace_back((i + jitter(rng)) / 8.0, (j + jitter(rng)) / 8.0);
        }
    for (double height : {0.03, 0.049, 1e-7, 0.0, -0.01}) {
        for (const auto& [x, y] : spots) {
            if (x > 1.0 - radius || y > 1.0 - radius) continue;
            const Vec3 centre(x, y, height);
            const auto contacts = contacts_of(grid, centre, radius);
            ASSERT_EQ(contacts.size(), 1u) << "centre " << centre.transpose();
            EXPECT_LT((contacts[0].point - Vec3(x, y, 0.0)).norm(), tolerance);
            EXPECT_LT((contacts[0].normal - Vec3::UnitZ()).norm(), 1e-9);
            EXPECT_NEAR(contacts[0].overlap, radius - height, tolerance);
            EXPECT_EQ(grid.feature_kind(contacts[0].feature), FeatureKind::face);
        }
    }
}

TEST(MeshContactGrid, GivesThreeContactsInABoxCorner) {
    // Reference: a sphere in a corner touches each of the three walls once, normals along the
    // axes, overlaps r - distance. Coarse box (corner-to-corner face diagonals, so a symmetric
    // centre sits exactly above a diagonal) and fine box.
    constexpr double radius = 0.1;
    const TriangleMesh coarse = make_box_tank(1.0, 1.0, 1.0, 1, 0.0);
    const TriangleMesh fine = test::make_fine_box(Vec3::Constant(-0.5), Vec3::Constant(0.5), 6, 4);
    for (const TriangleMesh* mesh : {&coarse, &fine}) {
        const MeshContactGrid grid(*mesh, radius);
        for (const Vec3& offset :
             {Vec3(0.05, 0.05, 0.05), Vec3(0.03, 0.06, 0.08), Vec3(0.09, 0.01, 0.05)}) {
            for (const Vec3& corner :
                 {Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 0.5, 0.5), Vec3(0.5, -0.5, 0.5)}) {
                const Vec3 inward = -corner.cwiseSign();
                const Vec3 centre = corner + offset.cwiseProduct(inward);
                const auto contacts = contacts_of(grid, centre, radius);
                ASSERT_EQ(contacts.size(), 3u) << centre.transpose();
                std::set<std::uint32_t> features;
                Vec3 normal_sum = Vec3::Zero();
                for (const auto& c : contacts) {
                    features.insert(c.feature);
                    normal_sum += c.normal;
                    EXPECT_EQ(grid.feature_kind(c.feature), FeatureKind::face);
                    const int axis =
                        c.normal.cwiseAbs().maxCoeff() > 0.0
                            ? static_cast<int>(std::distance(
                                  c.normal.data(),
                                  std::max_element(c.normal.data(), c.normal.data() + 3,
                                                   [](double a, double b) {
                                                       return std::abs(a) < std::abs(b);
                                                   })))
                            : 0;
                    EXPECT_NEAR(c.overlap, radius - offset[axis], tolerance);
                }
                EXPECT_EQ(features.size(), 3u);
                EXPECT_LT((normal_sum - inward).norm(), 1e-9) << centre.transpose();
            }
        }
    }
}

TEST(MeshContactGrid, GivesTwoContactsAlongABoxEdge) {
    constexpr double radius = 0.1;
    const TriangleMesh mesh = test::make_fine_box(Vec3::Zero(), Vec3::Ones(), 6, 8);
    const MeshContactGrid grid(mesh, radius);
    for (double x : {0.3, 1.0 / 3.0, 0.5, 0.61}) {
        const auto contacts = contacts_of(grid, Vec3(x, 0.04, 0.07), radius);
        ASSERT_EQ(contacts.size(), 2u) << x;
        EXPECT_NEAR(contacts[0].overlap, radius - 0.04, tolerance);  // deepest first
        EXPECT_LT((contacts[0].normal - Vec3::UnitY()).norm(), 1e-9);
        EXPECT_NEAR(contacts[1].overlap, radius - 0.07, tolerance);
        EXPECT_LT((contacts[1].normal - Vec3::UnitZ()).norm(), 1e-9);
    }
}

TEST(MeshContactGrid, PushesBackASpherePushedThroughAWall) {
    // centre 0.02 m behind the -x wall: one contact, normal +x (inward, back into the tank),
    // overlap r + 0.02
    constexpr double radius = 0.1;
    const TriangleMesh mesh = make_box_tank(2.0, 1.0, 1.0, 1, 0.0);
    const MeshContactGrid grid(mesh, radius);
    for (const Vec3& centre :
         {Vec3(-1.02, 0.1, -0.2), Vec3(-1.02, 0.0, 0.0), Vec3(-1.0, 0.2, 0.1)}) {
        const auto contacts = contacts_of(grid, centre, radius);
        ASSERT_EQ(contacts.size(), 1u) << centre.transpose();
        EXPECT_LT((contacts[0].normal - Vec3::UnitX()).norm(), 1e-9) << centre.transpose();
        EXPECT_NEAR(contacts[0].overlap, radius + (-1.0 - centre.x()), tolerance);
        EXPECT_LT((contacts[0].point - Vec3(-1.0, centre.y(), centre.z())).norm(), tolerance);
    }
}

TEST(MeshContactGrid, GivesOneEdgeContactOnAConvexRidge) {
    // the inner corner of the L at (1, 1) pokes into the cargo: a centre diagonally off it
    // touches the ridge edge once, normal from the edge to the centre
    constexpr double radius = 0.5;
    const TriangleMesh mesh = test::make_l_prism(2.0);
    const MeshContactGrid grid(mesh, radius);
    const Vec3 centre(0.7, 0.75, 1.0);
    const auto contacts = contacts_of(grid, centre, radius);
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_EQ(grid.feature_kind(contacts[0].feature), FeatureKind::edge);
    EXPECT_LT((contacts[0].point - Vec3(1.0, 1.0, 1.0)).norm(), tolerance);
    EXPECT_LT((contacts[0].normal - (centre - Vec3(1, 1, 1)).normalized()).norm(), 1e-12);
    EXPECT_NEAR(contacts[0].overlap, radius - (centre - Vec3(1, 1, 1)).norm(), tolerance);

    // over the face next to the ridge, only the face remains
    const auto beside = contacts_of(grid, Vec3(1.3, 0.8, 1.0), radius);
    ASSERT_EQ(beside.size(), 1u);
    EXPECT_EQ(grid.feature_kind(beside[0].feature), FeatureKind::face);
    EXPECT_LT((beside[0].normal + Vec3::UnitY()).norm(), 1e-12);
}

TEST(MeshContactGrid, IgnoresTheNeighbouringCompartmentAcrossABaffle) {
    // baffle 0.02 m thick; a sphere (r = 0.05 m) 0.02 m from compartment 0's baffle face is
    // within reach of compartment 1's face too, but only compartment 0 pushes it (normal -x)
    constexpr double radius = 0.05, baffle = 0.02;
    const TriangleMesh mesh = make_box_tank(2.0, 1.0, 1.0, 2, baffle);
    const MeshContactGrid grid(mesh, radius);
    const double face0 = -0.5 * baffle;  // compartment 0 ends here
    auto contacts = contacts_of(grid, Vec3(face0 - 0.02, 0.1, 0.0), radius);
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_LT((contacts[0].normal + Vec3::UnitX()).norm(), 1e-12);
    EXPECT_NEAR(contacts[0].overlap, radius - 0.02, tolerance);

    // the mirror case in compartment 1
    contacts = contacts_of(grid, Vec3(-face0 + 0.02, 0.1, 0.0), radius);
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_LT((contacts[0].normal - Vec3::UnitX()).norm(), 1e-12);

    // a centre that crossed into the baffle, nearer compartment 0, goes back to compartment 0
    contacts = contacts_of(grid, Vec3(face0 + 0.004, 0.1, 0.0), radius);
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_LT((contacts[0].normal + Vec3::UnitX()).norm(), 1e-12);
    EXPECT_NEAR(contacts[0].overlap, radius + 0.004, tolerance);
}

TEST(MeshContactGrid, KeepsTheDeepestWhenOutputIsShortAndNothingFarFromWalls) {
    constexpr double radius = 0.1;
    const TriangleMesh mesh = make_box_tank(1.0, 1.0, 1.0, 1, 0.0);
    const MeshContactGrid grid(mesh, radius);
    WallContact out[2];
    ASSERT_EQ(grid.find_contacts(Vec3(-0.47, -0.45, -0.41), radius, out, 2), 2);
    EXPECT_NEAR(out[0].overlap, radius - 0.03, tolerance);
    EXPECT_NEAR(out[1].overlap, radius - 0.05, tolerance);
    EXPECT_EQ(grid.find_contacts(Vec3::Zero(), radius, out, 2), 0);
    EXPECT_EQ(grid.find_contacts(Vec3(5, 5, 5), radius, out, 2), 0);
    EXPECT_EQ(grid.find_contacts(Vec3(NAN, 0, 0), radius, out, 2), 0);
}

TEST(MeshContactGrid, FeatureIdsAreSharedAndStable) {
    // ids: faces, then edges, then vertices; a closed box of 12 triangles has 18 edges and 8
    // vertices (Euler: V - E + F = 2)
    const TriangleMesh mesh = make_box_tank(1.0, 1.0, 1.0, 1, 0.0);
    const MeshContactGrid grid(mesh, 0.1);
    EXPECT_EQ(grid.feature_count(), 12u + 18u + 8u);
    EXPECT_EQ(grid.feature_kind(0), FeatureKind::face);
    EXPECT_EQ(grid.feature_kind(12), FeatureKind::edge);
    EXPECT_EQ(grid.feature_kind(30), FeatureKind::vertex);
    WallContact a[4], b[4];
    const Vec3 centre(0.1, 0.2, -0.45);
    ASSERT_EQ(grid.find_contacts(centre, 0.1, a, 4), 1);
    ASSERT_EQ(grid.find_contacts(centre + Vec3(1e-4, 0, 0), 0.1, b, 4), 1);
    EXPECT_EQ(a[0].feature, b[0].feature);
}

TEST(MeshContactGrid, GivesTheSameContactsFromManyThreads) {
    // the query is const and allocation-free: an OpenMP loop must reproduce the serial result
    // bit for bit
    const TriangleMesh mesh = make_cylinder_tank(0.5, 2.0, 2, 0.02, 32);
    constexpr double radius = 0.05;
    const MeshContactGrid grid(mesh, radius);
    constexpr int spheres = 20000;
    std::vector<Vec3> centres(spheres);
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Vec3& c : centres) c = Vec3(u(rng), 0.55 * u(rng), 0.55 * u(rng));
    std::vector<WallContact> serial(4 * spheres), parallel(4 * spheres);
    std::vector<int> serial_count(spheres), parallel_count(spheres);
    for (int i = 0; i < spheres; ++i)
        serial_count[i] = grid.find_contacts(centres[i], radius, &serial[4 * i], 4);
#pragma omp parallel for schedule(dynamic, 64)
    for (int i = 0; i < spheres; ++i)
        parallel_count[i] = grid.find_contacts(centres[i], radius, &parallel[4 * i], 4);
    int total = 0;
    for (int i = 0; i < spheres; ++i) {
        ASSERT_EQ(serial_count[i], parallel_count[i]);
        for (int k = 0; k < serial_count[i]; ++k) {
            EXPECT_EQ(serial[4 * i + k].feature, parallel[4 * i + k].feature);
            EXPECT_EQ(serial[4 * i + k].overlap, parallel[4 * i + k].overlap);
        }
        total += serial_count[i];
    }
    EXPECT_GT(total, 500);
}

TEST(MeshContactGrid, CandidateListGivesTheSameContactsWhileTheSphereStaysWithinTheSkin) {
    // the wall's Verlet list: triangles within radius + skin of a centre hold every contact of
    // the sphere while it moves less than skin / 2, bit for bit as the full query gives them
    const TriangleMesh mesh = make_cylinder_tank(0.5, 2.0, 3, 0.02, 24);
    constexpr double radius = 0.03, skin = 0.01;
    const MeshContactGrid grid(mesh, radius + skin);
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int compared = 0;
    for (int n = 0; n < 20000; ++n) {
        const Vec3 built(u(rng), 0.52 * u(rng), 0.52 * u(rng));
        std::uint32_t list[64];
        const int count = grid.near_triangles(built, radius + skin, list, 64);
        ASSERT_LE(count, 64);
        Vec3 step(u(rng), u(rng), u(rng));
        if (step.norm() > 1.0) step.normalize();
        const Vec3 centre = built + 0.5 * skin * step;
        WallContact full[8], listed[8];
        const int a = grid.find_contacts(centre, radius, full, 8);
        const int b = grid.find_contacts(centre, radius, {list, list + count}, listed, 8);
        ASSERT_EQ(a, b) << "centre " << centre.transpose();
        for (int k = 0; k < a; ++k) {
            EXPECT_EQ(full[k].feature, listed[k].feature);
            EXPECT_EQ(full[k].overlap, listed[k].overlap);
            EXPECT_EQ(full[k].normal, listed[k].normal);
            EXPECT_EQ(full[k].point, listed[k].point);
        }
        compared += a;
    }
    EXPECT_GT(compared, 1000) << "enough spheres touched a wall";
}

TEST(MeshContactGrid, RejectsBadInput) {
    const TriangleMesh mesh = make_box_tank(1.0, 1.0, 1.0, 1, 0.0);
    EXPECT_THROW(MeshContactGrid(mesh, 0.0), GeometryError);
    EXPECT_THROW(MeshContactGrid(TriangleMesh{}, 0.1), GeometryError);
    TriangleMesh degenerate = mesh;
    degenerate.triangles.push_back({0, 0, 1});
    degenerate.region.push_back(0);
    EXPECT_THROW(MeshContactGrid(degenerate, 0.1), GeometryError);
}

}  // namespace
}  // namespace cargodyn::geometry
