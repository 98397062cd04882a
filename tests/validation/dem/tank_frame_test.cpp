// Tank-frame formulation against a world-frame reference of the same prescribed motion.
// The reference integrates the spheres in the world frame (velocity Verlet, no inertial forces)
// against the moving tank walls, whose velocity at a contact is V_O + Omega x (p - O); contact
// springs are carried in world coordinates and turned with the tank, the objective counterpart
// of springs stored in tank coordinates. Both discretise the same equations, so the wrench on
// the tank must agree to discretisation error. Tolerance: 0.1 % of the cargo weight on every
// force component (torques divided by 0.1 m) at every sample; observed differences are ~1e-5.
#include "cargodyn/cargo/prescribed_motion.hpp"
#include "cargodyn/dem/tangential_spring.hpp"
#include "support/dem_scene.hpp"
#include "support/measured.hpp"

#include <gtest/gtest.h>

#include <map>

namespace cargodyn {
namespace {

using Law = dem::LinearSpringDashpot;

struct WorldReference {
    geometry::TriangleMesh tank;
    geometry::MeshContactGrid walls;
    Law::Pair pair, wall_pair;
    std::vector<Vec3> x, v, w;  // world frame, absolute spin
    std::vector<double> r, m, inertia;
    std::vector<Vec3> f, t;
    std::map<std::pair<std::size_t, std::size_t>, Vec3> pair_spring;  // world coordinates
    std::map<std::pair<std::size_t, std::uint32_t>, Vec3> wall_spring;
    Wrench wrench_tank;  // on the tank, about O, tank frame

    WorldReference(const geometry::TriangleMesh& mesh, const dem::Material& mat)
        : tank(mesh), walls(mesh, 0.01), pair(dem::make_pair<Law>(mat, mat)), wall_pair(dem::make_wall_pair<Law>(mat)) {}

    void forces(const TankMotion& tm, const Vec3& gravity, double dt) {
        const std::size_t n = x.size();
        f.assign(n, Vec3::Zero());
        t.assign(n, Vec3::Zero());
        for (std::size_t i = 0; i < n; ++i) f[i] = m[i] * gravity;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j) {
                const Vec3 d = x[i] - x[j];
                const double overlap = r[i] + r[j] - d.norm();
                auto key = std::make_pair(i, j);
                if (overlap <= 0) {
                    pair_spring.erase(key);
                    continue;
                }
                const Vec3 normal = d.normalized();
                const Vec3 v_rel = v[i] - v[j] - (r[i] * w[i] + r[j] * w[j]).cross(normal);
                const double vn = v_rel.dot(normal);
                const Vec3 vt = v_rel - vn * normal;
                const double m_eff = m[i] * m[j] / (m[i] + m[j]);
                const auto nl = Law::evaluate(pair, {overlap, d.norm(), r[i], r[j], r[i] * r[j] / (r[i] + r[j]), m_eff, vn});
                const Vec3 ft = dem::tangential_force(pair_spring.try_emplace(key, Vec3::Zero()).first->second, normal, vt, nl.kt, nl.ct, pair.mu, nl.friction_load, dt);
                const Vec3 force = nl.normal_force * normal + ft;
                f[i] += force, f[j] -= force;
                t[i] += -r[i] * normal.cross(ft), t[j] += -r[j] * normal.cross(ft);
            }
        const Mat3& rot = tm.rotation_tank_to_world;
        Wrench on_tank;
        for (std::size_t i = 0; i < n; ++i) {
            geometry::WallContact c[8];
            const Vec3 x_tank = rot.transpose() * (x[i] - tm.position);
            const int found = walls.find_contacts(x_tank, r[i], c, 8);
            for (int k = 0; k < found; ++k) {
                if (c[k].overlap <= 0) continue;
                const Vec3 normal = rot * c[k].normal;
                const Vec3 point = tm.position + rot * c[k].point;
                const Vec3 v_wall = tm.velocity + tm.angular_velocity.cross(point - tm.position);
                const Vec3 v_rel = v[i] - r[i] * w[i].cross(normal) - v_wall;
                const double vn = v_rel.dot(normal);
                const Vec3 vt = v_rel - vn * normal;
                const auto nl = Law::evaluate(wall_pair, {c[k].overlap, r[i] - c[k].overlap, r[i], 0.0, r[i], m[i], vn});
                const Vec3 ft = dem::tangential_force(wall_spring.try_emplace({i, c[k].feature}, Vec3::Zero()).first->second, normal, vt, nl.kt, nl.ct, wall_pair.mu, nl.friction_load, dt);
                const Vec3 force = nl.normal_force * normal + ft;
                f[i] += force;
                t[i] += -r[i] * normal.cross(ft);
                on_tank.force -= force;
                on_tank.torque += (point - tm.position).cross(-force);
            }
        }
        wrench_tank = rotate(rot.transpose(), on_tank);
    }

    void step(const TankMotion& from, const TankMotion& to, const Vec3& gravity, double dt) {
        for (std::size_t i = 0; i < x.size(); ++i) {
            v[i] += 0.5 * dt / m[i] * f[i];
            w[i] += 0.5 * dt / inertia[i] * t[i];
            x[i] += dt * v[i];
        }
        // springs turn with the tank (they are material vectors of the contacts)
        const Mat3 turn = to.rotation_tank_to_world * from.rotation_tank_to_world.transpose();
        for (auto& [k, s] : pair_spring) s = turn * s;
        for (auto& [k, s] : wall_spring) s = turn * s;
        forces(to, gravity, dt);
        for (std::size_t i = 0; i < x.size(); ++i) {
            v[i] += 0.5 * dt / m[i] * f[i];
            w[i] += 0.5 * dt / inertia[i] * t[i];
        }
    }
};

TEST(TankFrame, EqualsWorldFrameReferenceUnderRollAndTranslation) {
    const dem::Material mat = test::linear_material(0.5, 0.4, 2e5);
    const auto mesh = geometry::make_box_tank(0.1, 0.06, 0.06, 1, 0.0);
    const Vec3 gravity_world(0, 0, -standard_gravity);
    const double r = 0.008;
    // three small stacks (two spheres on the floor, one resting in the groove between them),
    // so particle-particle, particle-wall and tangential contacts all carry load
    particles::ParticleSet set;
    for (int j = 0; j < 3; ++j) {
        const double y = -0.018 + 0.018 * j, floor = -0.03;
        set.add(Vec3(-r, y, floor + r), r, mat.density);
        set.add(Vec3(r, y, floor + r), r, mat.density);
        set.add(Vec3(0.0, y, floor + r + std::sqrt(3.0) * r), r, mat.density);
    }
    const double weight = particles::total_mass(set) * standard_gravity;

    // roll about an axis 0.3 m below the tank (the tank swings sideways too). Spheres without
    // rolling resistance roll under any lateral load and, after about 0.1 s, hit the walls; the
    // timing of impacts is chaotic, so the comparison covers the smooth part before that, where
    // every inertial term (a_O, Omega, alpha) and all contact kinds carry load
    const auto roll = cargo::make_roll_sine(3.0 * M_PI / 180.0, 1.5, Vec3(0.0, 0.0, -0.3));
    const auto motion = [&](double t) { return roll->at(t); };
    const double dt = 1e-5;

    auto tank_frame = cargo::ParticleCargo(mesh, set, test::config_for(mat, "linear_spring_dashpot"), dt, gravity_world);
    WorldReference world(mesh, mat);
    const TankMotion m0 = motion(0.0);
    for (std::size_t i = 0; i < set.size(); ++i) {
        const Vec3 arm = m0.rotation_tank_to_world * set.x[i];
        world.x.push_back(m0.position + arm);
        world.v.push_back(m0.velocity + m0.angular_velocity.cross(arm));  // at rest in the tank
        world.w.push_back(m0.angular_velocity);
        world.r.push_back(set.radius[i]);
        world.m.push_back(set.mass[i]);
        world.inertia.push_back(set.inertia[i]);
    }
    world.forces(m0, gravity_world, dt);

    double worst = 0.0, largest = 0.0;
    TankMotion previous = m0;
    for (int k = 1; k <= 8000; ++k) {  // 0.08 s, before the stacks start to roll
        const double t = k * dt;
        tank_frame.advance(t, motion);
        const TankMotion now = motion(t);
        world.step(previous, now, gravity_world, dt);
        previous = now;
        if (k % 20 == 0) {
            const Wrench& a = tank_frame.wrench();
            const Wrench& b = world.wrench_tank;
            worst = std::max({worst, (a.force - b.force).cwiseAbs().maxCoeff(), (a.torque - b.torque).cwiseAbs().maxCoeff() / 0.1});
            largest = std::max(largest, a.force.cwiseAbs().maxCoeff());
        }
    }
    test::record_measuredf("largest difference %.2g of the weight (force, torque / 0.1 m); walls "
                           "carried up to %.3g W", worst / weight, largest / weight);
    EXPECT_LT(worst, 0.001 * weight) << "weight " << weight;
    EXPECT_GT(largest, 0.9 * weight) << "the walls carried the cargo";
    EXPECT_EQ(tank_frame.dem().contact_count(), 6u) << "the stacks stood";
}

}  // namespace
}  // namespace cargodyn
