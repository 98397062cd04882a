// vehicle::Truck: MuJoCo model ownership, the force stages of one step, and the tank seam.

#include "cargodyn/vehicle/truck.hpp"

#include <mujoco/mujoco.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cargodyn/core/error.hpp"
#include "cargodyn/vehicle/brake_lock.hpp"
#include "cargodyn/vehicle/tyre_models.hpp"
#include "cargodyn/vehicle/truck_mjcf.hpp"

namespace cargodyn::vehicle {

/// Indices into the MuJoCo model, looked up once by name.
struct Truck::Dofs {
    int tank_body, rear_frame_body, front_axle_body, rear_axle_body, linkage_body;
    std::array<int, wheel_count> wheel_body, axle_body, spin_dof;
    int steering_dof, compliance_dof, torsion_dof;
    int front_bounce_dof, front_roll_dof, rear_bounce_dof, rear_roll_dof;
    int x_dof, roll_qpos, pitch_qpos, yaw_qpos, roll_dof;
};

namespace {

Vec3 to_vec(const mjtNum* p) { return Vec3(p[0], p[1], p[2]); }

/// Column c of a MuJoCo row-major 3x3 matrix.
Vec3 column(const mjtNum* m, int c) { return Vec3(m[c], m[3 + c], m[6 + c]); }

int find_id(const mjModel* m, int type, const std::string& name) {
    const int id = mj_name2id(m, type, name.c_str());
    if (id < 0)
        throw Error(fmt::format("truck MJCF model: missing {} '{}' (expected the names written by "
                                "make_truck_mjcf)",
                                type == mjOBJ_BODY ? "body" : "joint", name));
    return id;
}

int find_dof(const mjModel* m, const std::string& joint) {
    return m->jnt_dofadr[find_id(m, mjOBJ_JOINT, joint)];
}

/// The DOF of a joint a rigid truck does not have (TruckParameters::rigid), or -1.
int find_optional_dof(const mjModel* m, const std::string& joint) {
    const int id = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
    return id < 0 ? -1 : m->jnt_dofadr[id];
}

/// Body velocity at its frame origin in world coordinates: {angular, linear}.
std::pair<Vec3, Vec3> body_velocity(const mjModel* m, const mjData* d, int body) {
    mjtNum v[6];
    mj_objectVelocity(m, d, mjOBJ_XBODY, body, v, 0);
    return {Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5])};
}

}  // namespace

Truck::Truck(const TruckParameters& parameters) : Truck(parameters, make_truck_mjcf(parameters)) {}

Truck::Truck(const TruckParameters& parameters, const std::string& mjcf_text)
    : parameters_(parameters), dofs_(std::make_unique<Dofs>()) {
    check_truck_parameters(parameters_);

    // load the MJCF text through MuJoCo's virtual file system (no temporary file)
    auto vfs = std::make_unique<mjVFS>();  // about 2 MB: not on the stack
    mj_defaultVFS(vfs.get());
    const char* file_name = "truck.xml";
    if (mj_makeEmptyFileVFS(vfs.get(), file_name, static_cast<int>(mjcf_text.size())) != 0)
        throw Error("truck MJCF model: cannot allocate MuJoCo virtual file");
    const int file = mj_findFileVFS(vfs.get(), file_name);
    std::copy(mjcf_text.begin(), mjcf_text.end(), static_cast<char*>(vfs->filedata[file]));
    char error[1000] = "";
    model_ = mj_loadXML(file_name, vfs.get(), error, sizeof(error));
    mj_deleteVFS(vfs.get());
    if (!model_) throw Error(fmt::format("truck MJCF model: MuJoCo could not load it: {}", error));
    model_->opt.timestep = parameters_.timestep;
    data_ = mj_makeData(model_);

    // names shared with make_truck_mjcf
    Dofs& n = *dofs_;
    const mjModel* m = model_;
    n.tank_body = find_id(m, mjOBJ_BODY, mjcf_names::tank_body);
    n.rear_frame_body = find_id(m, mjOBJ_BODY, mjcf_names::rear_frame_body);
    n.front_axle_body = find_id(m, mjOBJ_BODY, mjcf_names::front_axle_body);
    n.rear_axle_body = find_id(m, mjOBJ_BODY, mjcf_names::rear_axle_body);
    n.linkage_body = find_id(m, mjOBJ_BODY, mjcf_names::steering_linkage_body);
    const std::array<const char*, wheel_count> wheel_bodies = {
        "wheel_front_left", "wheel_front_right", "wheel_rear_left", "wheel_rear_right"};
    const std::array<const char*, wheel_count> spin_joints = {"spin_front_left", "spin_front_right",
                                                              "spin_rear_left", "spin_rear_right"};
    for (int i = 0; i < wheel_count; ++i) {
        n.wheel_body[i] = find_id(m, mjOBJ_BODY, wheel_bodies[i]);
        n.axle_body[i] = i < 2 ? n.front_axle_body : n.rear_axle_body;
        n.spin_dof[i] = find_dof(m, spin_joints[i]);
    }
    n.steering_dof = find_dof(m, mjcf_names::steering_joint);
    n.compliance_dof = find_dof(m, mjcf_names::steering_compliance_joint);
    n.torsion_dof = find_optional_dof(m, mjcf_names::frame_torsion_joint);
    n.front_bounce_dof = find_optional_dof(m, "front_axle_bounce");
    n.front_roll_dof = find_optional_dof(m, "front_axle_roll");
    n.rear_bounce_dof = find_optional_dof(m, "rear_axle_bounce");
    n.rear_roll_dof = find_optional_dof(m, "rear_axle_roll");
    n.x_dof = find_dof(m, "chassis_x");
    n.roll_dof = find_dof(m, "chassis_roll");
    n.roll_qpos = m->jnt_qposadr[find_id(m, mjOBJ_JOINT, "chassis_roll")];
    n.pitch_qpos = m->jnt_qposadr[find_id(m, mjOBJ_JOINT, "chassis_pitch")];
    n.yaw_qpos = m->jnt_qposadr[find_id(m, mjOBJ_JOINT, "chassis_yaw")];

    const auto loads = static_axle_loads(parameters_);
    for (int i = 0; i < wheel_count; ++i) {
        const AxleParameters& axle = i < 2 ? parameters_.front_axle : parameters_.rear_axle;
        tyres_[i] = make_tyre_model(axle.tyre.model);
        wheels_[i].static_normal_force = 0.5 * loads[i < 2 ? 0 : 1];
    }
    set_speed(0.0);
}

Truck::~Truck() {
    if (data_) mj_deleteData(data_);
    if (model_) mj_deleteModel(model_);
}

void Truck::set_speed(double speed) {
    mj_resetData(model_, data_);
    data_->qvel[dofs_->x_dof] = speed;
    const auto loads = static_axle_loads(parameters_);
    for (int i = 0; i < wheel_count; ++i) {
        const AxleParameters& axle = i < 2 ? parameters_.front_axle : parameters_.rear_axle;
        const double deflection = 0.5 * loads[i < 2 ? 0 : 1] / axle.tyre.vertical_stiffness;
        data_->qvel[dofs_->spin_dof[i]] = speed / (axle.tyre.unloaded_radius - deflection);
        tyres_[i]->reset(ContactKinematics{speed, 0.0, speed, controls_.road_friction});
        wheels_[i].normal_force = wheels_[i].static_normal_force;
        wheels_[i].longitudinal_velocity = speed;
    }
    mj_forward(model_, data_);
    tank_velocity_before_ = body_velocity(model_, data_, dofs_->tank_body).second;
    tank_angular_velocity_before_ = Vec3::Zero();
    kinematics_stale_ = false;
    front_axle_at_step_start_ = front_axle_position();
}

void Truck::restart_clock(double distance) {
    data_->qpos[model_->jnt_qposadr[model_->dof_jntid[dofs_->x_dof]]] -= distance;

    data_->time = 0.0;
    front_axle_at_step_start_.x() -= distance;
    kinematics_stale_ = true;
}

void Truck::take_static_normal_forces() {
    for (auto& w : wheels_) w.static_normal_force = w.normal_force;
}

void Truck::step() {
    // positions, velocities, mass matrix and bias forces of the current state (t_n)
    mj_step1(model_, data_);
    kinematics_stale_ = false;
    const auto [omega, v] = body_velocity(model_, data_, dofs_->tank_body);
    tank_velocity_before_ = v;
    tank_angular_velocity_before_ = omega;
    front_axle_at_step_start_ = to_vec(data_->xpos + 3 * dofs_->front_axle_body);
    front_axle_at_step_start_.z() = 0.0;

    // our forces, in this order: the brakes last, as they react to all the others
    mju_zero(data_->qfrc_applied, model_->nv);
    compute_wheel_forces();
    add_damping_and_steering();
    add_cargo_wrench();
    add_brake_torques();

    // accelerations and semi-implicit Euler integration
    const double t = data_->time;
    mj_step2(model_, data_);
    kinematics_stale_ = true;
    check_stable(t);
    advance_tyres();
    check_finite();
}

void Truck::check_stable(double t) const {
    // MuJoCo resets the state to the model's initial one when an acceleration, velocity or
    // position becomes huge or non-finite, and goes on: stop instead of running on from a reset
    const struct {
        int warning;
        const char* what;
    } checks[] = {{mjWARN_BADQACC, "acceleration"}, {mjWARN_BADQVEL, "velocity"}, {mjWARN_BADQPOS, "position"}};
    for (const auto& c : checks)
        if (data_->warning[c.warning].number > 0) {
            const int dof = data_->warning[c.warning].lastinfo;
            const char* joint = dof >= 0 && dof < model_->nv ? mj_id2name(model_, mjOBJ_JOINT, model_->dof_jntid[dof]) : nullptr;
            throw SimulationError(fmt::format(
                "truck: the simulation became unstable at t = {:.6f} s: MuJoCo found a huge or non-finite {} "
                "at DOF {} (joint '{}') and reset the state; the forces on the truck (the cargo's, the tyres') "
                "grew without bound",
                t, c.what, dof, joint ? joint : "?"));
        }
}

TruckState Truck::save_state() const {
    const mjModel* m = model_;
    const mjData* d = data_;
    TruckState s;
    s.time = d->time;
    s.qpos.assign(d->qpos, d->qpos + m->nq);
    s.qvel.assign(d->qvel, d->qvel + m->nv);
    s.act.assign(d->act, d->act + m->na);
    s.qacc_warmstart.assign(d->qacc_warmstart, d->qacc_warmstart + m->nv);
    for (int i = 0; i < wheel_count; ++i) s.tyres[i] = tyres_[i]->clone();
    s.wheels = wheels_;
    s.controls = controls_;
    s.cargo_wrench = cargo_wrench_;
    s.energy = energy_;
    s.tank_velocity_before = tank_velocity_before_;
    s.tank_angular_velocity_before = tank_angular_velocity_before_;
    s.front_axle_at_step_start = front_axle_at_step_start_;
    return s;
}

void Truck::restore_state(const TruckState& s) {
    const mjModel* m = model_;
    mjData* d = data_;
    if (s.qpos.size() != static_cast<std::size_t>(m->nq) ||
        s.qvel.size() != static_cast<std::size_t>(m->nv) ||
        s.act.size() != static_cast<std::size_t>(m->na) ||
        s.qacc_warmstart.size() != static_cast<std::size_t>(m->nv))
        throw Error(fmt::format("truck state: sizes qpos {}, qvel {}, act {} do not match the "
                                "model's nq {}, nv {}, na {}",
                                s.qpos.size(), s.qvel.size(), s.act.size(), m->nq, m->nv, m->na));
    for (int i = 0; i < wheel_count; ++i)
        if (!s.tyres[i]) throw Error(fmt::format("truck state: no tyre state for wheel {}", i));
    d->time = s.time;
    std::copy(s.qpos.begin(), s.qpos.end(), d->qpos);
    std::copy(s.qvel.begin(), s.qvel.end(), d->qvel);
    std::copy(s.act.begin(), s.act.end(), d->act);
    std::copy(s.qacc_warmstart.begin(), s.qacc_warmstart.end(), d->qacc_warmstart);
    for (int i = 0; i < wheel_count; ++i) tyres_[i] = s.tyres[i]->clone();
    wheels_ = s.wheels;
    controls_ = s.controls;
    cargo_wrench_ = s.cargo_wrench;
    energy_ = s.energy;
    tank_velocity_before_ = s.tank_velocity_before;
    tank_angular_velocity_before_ = s.tank_angular_velocity_before;
    front_axle_at_step_start_ = s.front_axle_at_step_start;
    // poses follow from qpos and qvel at the next query or step, as after a step
    kinematics_stale_ = true;
}

void Truck::compute_wheel_forces() {
    const mjModel* m = model_;
    mjData* d = data_;
    // the road plane through the origin (the tilt table's axis is the world x axis) and the
    // velocity of its points, which rotate with it
    const double tilt = controls_.road_tilt;
    const Vec3 up(0.0, -std::sin(tilt), std::cos(tilt));
    const Vec3 road_spin(controls_.road_tilt_rate, 0.0, 0.0);
    energy_ = TruckEnergy{d->energy[1], d->energy[0], 0.0, 0.0};

    for (int i = 0; i < wheel_count; ++i) {
        const AxleParameters& axle = i < 2 ? parameters_.front_axle : parameters_.rear_axle;
        const TyreParameters& tyre = axle.tyre;
        WheelState& w = wheels_[i];
        const int wheel = dofs_->wheel_body[i];

        // wheel geometry: spin axis of the (unsteered) axle, heading of the steered tyre
        const Vec3 centre = to_vec(d->xpos + 3 * wheel);
        const Vec3 spin_axis = column(d->xmat + 9 * dofs_->axle_body[i], 1);
        const Vec3 tyre_axis = i < 2 ? column(d->xmat + 9 * dofs_->linkage_body, 1) : spin_axis;
        const Vec3 heading = tyre_axis.cross(up).normalized();
        const Vec3 lateral = up.cross(heading);
        const Vec3 down = -(up - up.dot(tyre_axis) * tyre_axis).normalized();
        const double loaded_radius = centre.dot(up) / -down.dot(up);
        const Vec3 contact = centre + loaded_radius * down;
        const double deflection = tyre.unloaded_radius - loaded_radius;

        // velocity of the contact point without the spin, and the tread's rolling speed
        const auto [omega_wheel, v_centre] = body_velocity(m, d, wheel);
        const Vec3 omega_axle = body_velocity(m, d, dofs_->axle_body[i]).first;
        const Vec3 v_contact = v_centre + omega_axle.cross(contact - centre);
        const double spin = omega_wheel.dot(spin_axis);
        // rolling radius = loaded radius: the tread slip is then the slip of the rigid wheel's
        // contact point, so tyre-force work equals slip loss (r_0 - d/3 would add ~6 % of the
        // rolling resistance as a spurious loss in a rigid-wheel multibody model)
        const double effective_radius = std::min(loaded_radius, tyre.unloaded_radius);

        ContactKinematics& k = contact_[i];
        k.longitudinal_velocity = v_contact.dot(heading);
        k.lateral_velocity = v_contact.dot(lateral);
        k.rolling_velocity = spin * effective_radius;
        k.friction = controls_.road_friction;

        // vertical spring-damper against the road plane; no pull when the wheel lifts
        double fz = 0.0;
        if (deflection > 0.0) {
            const double deflection_rate = (v_centre - road_spin.cross(centre)).dot(up) / down.dot(up);
            fz = std::max(0.0, tyre.vertical_stiffness * deflection +
                                   tyre.vertical_damping * deflection_rate);
            energy_.tyre_spring += 0.5 * tyre.vertical_stiffness * deflection * deflection;
        }
        const TyreForces f = tyres_[i]->forces(k, fz);

        // tyre force at the contact point on the wheel, with the rolling-resistance moment (a
        // road moment against the spin, f_r F_z times the loaded radius); the aligning moment
        // acts on the steered linkage at the front, on the wheel (and so the axle) at the rear
        const double rolling_moment = -rolling_resistance(tyre.model) * fz * loaded_radius *
                                      std::tanh(k.rolling_velocity / 0.05);
        const Vec3 force = f.longitudinal * heading + f.lateral * lateral + fz * up;
        Vec3 torque = rolling_moment * spin_axis;
        if (i >= 2) torque += f.aligning_moment * up;
        mj_applyFT(m, d, force.data(), torque.data(), contact.data(), wheel, d->qfrc_applied);
        if (i < 2) {
            const Vec3 aligning = f.aligning_moment * up;
            const Vec3 zero = Vec3::Zero();
            mj_applyFT(m, d, zero.data(), aligning.data(), contact.data(), dofs_->linkage_body,
                       d->qfrc_applied);
        }
        energy_.rolling_resistance_power -= rolling_moment * spin;

        // drive torque between axle and wheel
        d->qfrc_applied[dofs_->spin_dof[i]] += controls_.drive_torque[i];

        w.normal_force = fz;
        w.longitudinal_force = f.longitudinal;
        w.lateral_force = f.lateral;
        w.aligning_moment = f.aligning_moment;
        w.spin = spin;
        w.slip_ratio = f.slip_ratio;
        w.slip_angle = f.slip_angle;
        w.longitudinal_velocity = k.longitudinal_velocity;
        w.relative_spin = std::abs(k.longitudinal_velocity) > 0.1
                              ? k.rolling_velocity / k.longitudinal_velocity
                              : 1.0;
        w.effective_radius = effective_radius;
        w.loaded_radius = loaded_radius;
    }
}

void Truck::add_damping_and_steering() {
    const Dofs& n = *dofs_;
    mjData* d = data_;
    // a rigid truck has no suspension or torsion DOF (find_optional_dof gave -1)
    const auto damp = [&](int dof, double c) {
        if (dof >= 0) d->qfrc_applied[dof] -= c * d->qvel[dof];
    };

    // suspension dampers (per side c, spacing s: bounce 2c, roll c s^2/2) and frame torsion
    for (const auto& [axle, bounce, roll] :
         {std::tuple{&parameters_.front_axle, n.front_bounce_dof, n.front_roll_dof},
          std::tuple{&parameters_.rear_axle, n.rear_bounce_dof, n.rear_roll_dof}}) {
        damp(bounce, 2.0 * axle->spring_damping);
        damp(roll, 0.5 * axle->spring_damping * axle->spring_spacing * axle->spring_spacing);
    }
    damp(n.torsion_dof, parameters_.frame.torsion_damping);

    // steering servo towards the actuator angle, and the damped compliance
    const SteeringParameters& s = parameters_.steering;
    const double command = std::clamp(controls_.steering_angle, -s.max_angle, s.max_angle);
    d->qfrc_applied[n.steering_dof] +=
        s.servo_stiffness * (command - d->qpos[model_->jnt_qposadr[model_->dof_jntid[n.steering_dof]]]);
    damp(n.steering_dof, s.servo_damping);
    damp(n.compliance_dof, s.compliance_damping);
}

void Truck::add_cargo_wrench() {
    const Vec3 point = to_vec(data_->xpos + 3 * dofs_->tank_body);
    mj_applyFT(model_, data_, cargo_wrench_.force.data(), cargo_wrench_.torque.data(), point.data(),
               dofs_->tank_body, data_->qfrc_applied);
}

void Truck::add_brake_torques() {
    const mjModel* m = model_;
    mjData* d = data_;
    const int nv = m->nv;
    const double dt = m->opt.timestep;
    BrakeLockProblem problem;
    bool any_brake = false;
    for (int i = 0; i < wheel_count; ++i) {
        problem.available_torque[i] = std::max(0.0, controls_.brake_torque[i]);
        any_brake = any_brake || problem.available_torque[i] > 0.0;
    }
    for (int i = 0; i < wheel_count; ++i) {
        wheels_[i].brake_torque = 0.0;
        wheels_[i].is_locked = false;
    }
    if (!any_brake) return;

    // spins at the end of the step without brakes: qvel + dt M^-1 (passive - bias + applied)
    std::vector<mjtNum> force(nv), acceleration(nv);
    for (int k = 0; k < nv; ++k) force[k] = d->qfrc_passive[k] - d->qfrc_bias[k] + d->qfrc_applied[k];
    mj_solveM(m, d, acceleration.data(), force.data(), 1);
    for (int i = 0; i < wheel_count; ++i)
        problem.free_spin[i] = d->qvel[dofs_->spin_dof[i]] + dt * acceleration[dofs_->spin_dof[i]];

    // response of the spins to a unit torque on each spin DOF: dt M^-1 restricted to the spins
    for (int j = 0; j < wheel_count; ++j) {
        std::fill(force.begin(), force.end(), 0.0);
        force[dofs_->spin_dof[j]] = 1.0;
        mj_solveM(m, d, acceleration.data(), force.data(), 1);
        for (int i = 0; i < wheel_count; ++i)
            problem.response[i][j] = dt * acceleration[dofs_->spin_dof[i]];
    }

    const BrakeLockSolution solution = solve_brake_lock(problem);
    for (int i = 0; i < wheel_count; ++i) {
        d->qfrc_applied[dofs_->spin_dof[i]] += solution.torque[i];
        wheels_[i].brake_torque = solution.torque[i];
        wheels_[i].is_locked = solution.locked[i];
    }
}

void Truck::advance_tyres() {
    for (int i = 0; i < wheel_count; ++i) tyres_[i]->advance(contact_[i], model_->opt.timestep);
}

void Truck::check_finite() const {
    for (int k = 0; k < model_->nv; ++k) {
        if (!std::isfinite(data_->qvel[k]) || !std::isfinite(data_->qpos[k]))
            throw SimulationError(fmt::format(
                "truck: non-finite state after stage 'mj_step2' at t = {:.6f} s, joint '{}'",
                data_->time, mj_id2name(model_, mjOBJ_JOINT, model_->dof_jntid[k])));
    }
}

void Truck::refresh_kinematics() const {
    // after mj_step the poses are one step stale (architecture.md): recompute them
    if (!kinematics_stale_) return;
    mj_kinematics(model_, data_);
    mj_comPos(model_, data_);
    mj_comVel(model_, data_);
    kinematics_stale_ = false;
}

TankMotion Truck::tank_motion() const {
    refresh_kinematics();
    const int b = dofs_->tank_body;
    TankMotion t;
    t.position = to_vec(data_->xpos + 3 * b);
    // from the body's quaternion (MuJoCo: w, x, y, z), through the conversion an FMU master's
    // orientation input goes through as well (rotation_of)
    const mjtNum* q = data_->xquat + 4 * b;
    t.orientation = Quat(q[0], q[1], q[2], q[3]);
    t.rotation_tank_to_world = rotation_of(t.orientation);
    const auto [omega, v] = body_velocity(model_, data_, b);
    t.velocity = v;
    t.angular_velocity = omega;
    const double dt = model_->opt.timestep;
    if (data_->time > 0.0) {
        t.acceleration = (v - tank_velocity_before_) / dt;
        t.angular_acceleration = (omega - tank_angular_velocity_before_) / dt;
    }
    return t;
}

double Truck::time() const { return data_->time; }
double Truck::timestep() const { return model_->opt.timestep; }
int Truck::degrees_of_freedom() const { return model_->nv; }

double Truck::steering_angle() const {
    return joint_position(mjcf_names::steering_joint) +
           joint_position(mjcf_names::steering_compliance_joint);
}

Vec3 Truck::cardan_angles() const {
    const Dofs& n = *dofs_;
    return Vec3(data_->qpos[n.roll_qpos], data_->qpos[n.pitch_qpos], data_->qpos[n.yaw_qpos]);
}

Vec3 Truck::cardan_rates() const {
    const Dofs& n = *dofs_;
    // joint order yaw, pitch, roll: the roll DOF follows pitch, which follows yaw
    return Vec3(data_->qvel[n.roll_dof], data_->qvel[n.roll_dof - 1], data_->qvel[n.roll_dof - 2]);
}

Vec3 Truck::centre_of_gravity() const {
    refresh_kinematics();
    return to_vec(data_->subtree_com + 3 * dofs_->rear_frame_body);
}

Vec3 Truck::velocity() const {
    const int x = dofs_->x_dof;
    return Vec3(data_->qvel[x], data_->qvel[x + 1], data_->qvel[x + 2]);
}

Vec3 Truck::front_axle_position() const {
    refresh_kinematics();
    Vec3 p = to_vec(data_->xpos + 3 * dofs_->front_axle_body);
    p.z() = 0.0;
    return p;
}

double Truck::frame_torsion() const {
    const int dof = dofs_->torsion_dof;
    return dof < 0 ? 0.0 : data_->qpos[model_->jnt_qposadr[model_->dof_jntid[dof]]];
}

double Truck::joint_position(const std::string& joint) const {
    return data_->qpos[model_->jnt_qposadr[find_id(model_, mjOBJ_JOINT, joint)]];
}

double Truck::joint_velocity(const std::string& joint) const {
    return data_->qvel[model_->jnt_dofadr[find_id(model_, mjOBJ_JOINT, joint)]];
}

}  // namespace cargodyn::vehicle
