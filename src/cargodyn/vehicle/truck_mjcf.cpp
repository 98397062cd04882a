// MJCF writer for the truck. Body origins: rear frame at the torsion-joint point (the Cardan
// angles rotate about it), axles at their roll centres, wheels at their centres.

#include "cargodyn/vehicle/truck_mjcf.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace cargodyn::vehicle {

namespace {

std::string vec(const Vec3& v) { return fmt::format("{:.9g} {:.9g} {:.9g}", v.x(), v.y(), v.z()); }

/// An <inertial> element for a body whose origin is `origin` (vehicle frame).
std::string inertial(const BodyMass& b, const Vec3& origin) {
    const double mass = std::max(b.mass, 1e-6);
    const Vec3 i = b.inertia.cwiseMax(1e-6);
    return fmt::format(
        "<inertial pos=\"{}\" mass=\"{:.9g}\" fullinertia=\"{:.9g} {:.9g} {:.9g} {:.9g} {:.9g} "
        "{:.9g}\"/>",
        vec(b.centre - origin), mass, i.x(), i.y(), i.z(), b.products.x(), b.products.y(),
        b.products.z());
}

/// The axle body with its bounce and roll joints and two wheels (front: with the steering pair).
std::string axle_body(const TruckParameters& t, const AxleParameters& a, double axle_load,
                      bool front, const Vec3& parent_origin) {
    const char* tag = front ? "front" : "rear";
    const double g = t.gravity;
    const double wheel_z = static_wheel_centre_height(a, axle_load);
    const Vec3 origin(a.position_x, 0.0, a.roll_centre_height);
    const double unsprung = a.mass + 2.0 * a.tyre.wheel_mass;
    const double sprung_load = axle_load - unsprung * g;
    const double bounce_stiffness = 2.0 * a.spring_stiffness;
    const double roll_stiffness =
        0.5 * a.spring_stiffness * a.spring_spacing * a.spring_spacing + a.anti_roll_stiffness;
    const double steering_mass = front ? 1.0 : 0.0;  // each of the two steering bodies [kg]

    BodyMass beam{a.mass - 2.0 * steering_mass, Vec3(a.position_x, 0.0, wheel_z), a.inertia, Vec3::Zero()};
    std::string s = fmt::format("<body name=\"{}_axle\" pos=\"{}\">\n", tag,
                                vec(origin - parent_origin));
    if (!t.rigid) {  // a rigid truck's axle is welded to the frame
        s += fmt::format(
            "  <joint name=\"{0}_axle_bounce\" type=\"slide\" axis=\"0 0 1\" stiffness=\"{1:.9g}\" "
            "springref=\"{2:.9g}\"/>\n",
            tag, bounce_stiffness, -sprung_load / bounce_stiffness);
        s += fmt::format(
            "  <joint name=\"{}_axle_roll\" type=\"hinge\" axis=\"1 0 0\" stiffness=\"{:.9g}\"/>\n",
            tag, roll_stiffness);
    }
    s += "  " + inertial(beam, origin) + "\n";
    s += fmt::format(
        "  <geom type=\"capsule\" fromto=\"0 {0:.6g} {1:.6g} 0 {2:.6g} {1:.6g}\" size=\"0.06\"/>\n",
        -0.5 * t.track, wheel_z - a.roll_centre_height, 0.5 * t.track);
    if (front) {
        const SteeringParameters& st = t.steering;
        const Vec3 steer_origin(a.position_x, 0.0, wheel_z);
        s += fmt::format("  <body name=\"steering_box\" pos=\"{}\">\n", vec(steer_origin - origin));
        s += fmt::format("    <joint name=\"{}\" type=\"hinge\" axis=\"0 0 1\"/>\n",
                         mjcf_names::steering_joint);
        s += "    " + inertial({steering_mass, steer_origin, {0.6 * st.inertia, 0.6 * st.inertia, st.inertia}, Vec3::Zero()},
                               steer_origin) + "\n";
        s += fmt::format("    <body name=\"{}\" pos=\"0 0 0\">\n", mjcf_names::steering_linkage_body);
        s += fmt::format(
            "      <joint name=\"{}\" type=\"hinge\" axis=\"0 0 1\" stiffness=\"{:.9g}\"/>\n",
            mjcf_names::steering_compliance_joint, st.compliance_stiffness);
        s += "      " + inertial({steering_mass, steer_origin,
                                  {0.6 * st.compliance_inertia, 0.6 * st.compliance_inertia,
                                   st.compliance_inertia}, Vec3::Zero()}, steer_origin) + "\n";
        s += "    </body>\n  </body>\n";
    }
    for (int side = 0; side < 2; ++side) {
        const char* side_name = side == 0 ? "left" : "right";
        const double y = side == 0 ? 0.5 * t.track : -0.5 * t.track;
        const Vec3 centre(a.position_x, y, wheel_z);
        const double j = a.tyre.spin_inertia;
        s += fmt::format("  <body name=\"wheel_{}_{}\" pos=\"{}\">\n", tag, side_name,
                         vec(centre - origin));
        s += fmt::format("    <joint name=\"spin_{}_{}\" type=\"hinge\" axis=\"0 1 0\"/>\n", tag,
                         side_name);
        s += "    " + inertial({a.tyre.wheel_mass, centre, {0.55 * j, j, 0.55 * j}, Vec3::Zero()}, centre) +
             "\n";
        s += fmt::format(
            "    <geom type=\"cylinder\" euler=\"1.5707963 0 0\" size=\"{:.6g} 0.15\"/>\n",
            a.tyre.unloaded_radius);
        s += "  </body>\n";
    }
    s += "</body>\n";
    return s;
}

std::string indent(const std::string& text, int spaces) {
    std::string out, pad(spaces, ' ');
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        out += pad + text.substr(start, end - start + 1);
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return out;
}

}  // namespace

std::string make_truck_mjcf(const TruckParameters& t) {
    const auto loads = static_axle_loads(t);
    const Vec3 joint = t.frame.torsion_joint;
    const Vec3 tank = t.tank.reference_point;

    std::string s = fmt::format(
        "<!-- {} : generated by cargodyn::vehicle::make_truck_mjcf from the vehicle TOML file.\n"
        "{}"
        "     tyre, brake, damper and cargo forces are applied by cargodyn (docs/vehicle.md). -->\n"
        "<mujoco model=\"{}\">\n"
        "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
        "  <option timestep=\"{:.9g}\" integrator=\"Euler\" gravity=\"0 0 {:.9g}\">\n"
        "    <flag contact=\"disable\" energy=\"enable\"/>\n"
        "  </option>\n"
        "  <default><geom contype=\"0\" conaffinity=\"0\" rgba=\"0.6 0.6 0.65 1\"/></default>\n"
        "  <worldbody>\n",
        t.name,
        t.rigid ? "     12 DOF, a rigid truck (rigid = true): chassis x y z yaw pitch roll (Cardan),\n"
                  "     steering, steering compliance, four wheel spins. Contacts are off:\n"
                : "     17 DOF: chassis x y z yaw pitch roll (Cardan), frame torsion, front and rear axle\n"
                  "     bounce and roll, steering, steering compliance, four wheel spins. Contacts are off:\n",
        t.name, t.timestep, -t.gravity);

    std::string chassis = fmt::format("<body name=\"{}\" pos=\"{}\">\n",
                                      mjcf_names::rear_frame_body, vec(joint));
    chassis +=
        "  <joint name=\"chassis_x\" type=\"slide\" axis=\"1 0 0\"/>\n"
        "  <joint name=\"chassis_y\" type=\"slide\" axis=\"0 1 0\"/>\n"
        "  <joint name=\"chassis_z\" type=\"slide\" axis=\"0 0 1\"/>\n"
        "  <joint name=\"chassis_yaw\" type=\"hinge\" axis=\"0 0 1\"/>\n"
        "  <joint name=\"chassis_pitch\" type=\"hinge\" axis=\"0 1 0\"/>\n"
        "  <joint name=\"chassis_roll\" type=\"hinge\" axis=\"1 0 0\"/>\n";
    chassis += "  " + inertial(t.frame.rear, joint) + "\n";
    chassis += fmt::format(
        "  <geom type=\"box\" pos=\"{}\" size=\"{:.6g} 0.45 0.12\"/>\n",
        vec(Vec3(0.5 * (t.rear_axle.position_x - t.outline.rear_overhang + joint.x()), 0,
                 t.frame.rear.centre.z()) - joint),
        0.5 * (joint.x() - t.rear_axle.position_x + t.outline.rear_overhang));

    // tank shell and the rigid cargo welded to it (no joints)
    chassis += fmt::format("  <body name=\"{}\" pos=\"{}\">\n", mjcf_names::tank_body,
                           vec(tank - joint));
    chassis += "    " + inertial(t.tank.shell, tank) + "\n";
    chassis += "    <geom type=\"box\" size=\"2.5 1.1 0.8\" rgba=\"0.8 0.8 0.85 0.5\"/>\n";
    chassis += fmt::format("    <body name=\"{}\" pos=\"{}\">\n", mjcf_names::cargo_body,
                           vec(t.tank.cargo.centre - tank));
    chassis += "      " + inertial(t.tank.cargo, t.tank.cargo.centre) + "\n";
    chassis += "    </body>\n  </body>\n";

    chassis += indent(axle_body(t, t.rear_axle, loads[1], false, joint), 2);

    // front frame half on the torsion joint, carrying the front axle
    chassis += fmt::format("  <body name=\"{}\" pos=\"0 0 0\">\n", mjcf_names::front_frame_body);
    if (!t.rigid)
        chassis += fmt::format(
            "    <joint name=\"{}\" type=\"hinge\" axis=\"1 0 0\" stiffness=\"{:.9g}\"/>\n",
            mjcf_names::frame_torsion_joint, t.frame.torsion_stiffness);
    chassis += "    " + inertial(t.frame.front, joint) + "\n";
    chassis += fmt::format(
        "    <geom type=\"box\" pos=\"{}\" size=\"{:.6g} 1.2 0.9\" rgba=\"0.7 0.2 0.2 1\"/>\n",
        vec(t.frame.front.centre + Vec3(0, 0, 0.6) - joint), 0.5 * t.outline.front_overhang + 0.4);
    chassis += indent(axle_body(t, t.front_axle, loads[0], true, joint), 4);
    chassis += "  </body>\n</body>\n";

    s += indent(chassis, 4);
    s += "  </worldbody>\n</mujoco>\n";
    return s;
}

}  // namespace cargodyn::vehicle
