// Roll-plane model of the truck on a tilt table: four roll angles (front and rear frame half,
// front and rear axle) in moment equilibrium, a 4x4 linear system per tilt angle and set of
// lifted wheels. Equations (R1)-(R6): docs/models/rollover.md.

#include "cargodyn/vehicle/roll_plane.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <numbers>
#include <variant>

#include "cargodyn/core/error.hpp"

namespace cargodyn::vehicle {

namespace {

using Matrix = Eigen::Matrix4d;
using Vector = Eigen::Vector4d;
using Lifted = std::array<bool, 2>;

// unknowns: roll of the front and rear frame half, then of the front and rear axle
int sprung_row(int axle) { return axle; }
int axle_row(int axle) { return 2 + axle; }

const AxleParameters& axle_of(const TruckParameters& t, int i) {
    return i == 0 ? t.front_axle : t.rear_axle;
}

double unsprung_mass(const AxleParameters& a) { return a.mass + 2.0 * a.tyre.wheel_mass; }

/// Tread stiffness of both tyres of an axle at standstill: the slip state is a spring
/// C_Falpha0 / sigma_alpha per tyre (at the reference load) [N/m].
double axle_lateral_stiffness(const AxleParameters& a) {
    return 2.0 * std::visit(
                     [](const auto& p) { return p.cornering_stiffness / p.lateral_relaxation_length; },
                     a.tyre.model);
}

/// What the moment equations of one axle and its frame half need at one tilt angle.
struct AxleTerms {
    double normal_load;        ///< N_i, both tyres [N]
    double lateral_load;       ///< F_y,i, both tyres, uphill [N]
    double joint_normal;       ///< V_i: what the axle passes to the frame, normal [N]
    double joint_lateral;      ///< H_i: the same, lateral [N]
    double roll_centre;        ///< z_R,i: roll centre above the platform [m]
    double roll_centre_to_hinge;  ///< z_R,i - z_J: roll centre above the torsion axis [m]
    double unsprung_moment;    ///< m_a g (z_w - h_c): unsprung weight times its height above R [N m]
    double tyre_stiffness;     ///< k_z of one wheel [N/m]
    double suspension_roll_stiffness;  ///< K_s = k s^2 / 2 + K_arb [N m/rad]
    double lateral_deflection;  ///< F_y,i / k_y,i [m]
    double patch_shift;        ///< the same where the normal force stays at the patch, else 0 [m]
};

AxleTerms axle_terms(const TruckParameters& t, int i, double static_load, double alpha,
                     const RollPlaneOptions& options) {
    const AxleParameters& a = axle_of(t, i);
    const double g = t.gravity, c = std::cos(alpha), s = std::sin(alpha);
    const double unsprung = unsprung_mass(a);
    AxleTerms r{};
    // axle shares by the lever rule, in both directions: pitch and yaw balances are the same
    r.normal_load = static_load * c;
    r.lateral_load = static_load * s;
    r.joint_normal = r.normal_load - unsprung * g * c;
    r.joint_lateral = r.lateral_load - unsprung * g * s;
    // the design position is the level equilibrium: tilted, tyres and springs carry cos(alpha)
    // of their loads and extend by the rest
    const double tyre_rise = (1.0 - c) * static_load / (2.0 * a.tyre.vertical_stiffness);
    const double spring_rise =
        t.rigid ? 0.0 : (1.0 - c) * (static_load - unsprung * g) / (2.0 * a.spring_stiffness);
    r.roll_centre = a.roll_centre_height + tyre_rise;
    r.roll_centre_to_hinge = a.roll_centre_height - t.frame.torsion_joint.z() - spring_rise;
    r.unsprung_moment =
        unsprung * g * (static_wheel_centre_height(a, static_load) - a.roll_centre_height);
    r.tyre_stiffness = a.tyre.vertical_stiffness;
    r.suspension_roll_stiffness =
        0.5 * a.spring_stiffness * a.spring_spacing * a.spring_spacing + a.anti_roll_stiffness;
    r.lateral_deflection = r.lateral_load / axle_lateral_stiffness(a);
    r.patch_shift = options.normal_force_at_tread_patch ? r.lateral_deflection : 0.0;
    return r;
}

/// Sum of m g (z - z_J) over the bodies of each frame half [N m]: the front half is the cab and
/// front frame, the rear half the rear frame with the tank shell and the cargo welded to it.
std::array<double, 2> sprung_moments(const TruckParameters& t) {
    const double g = t.gravity, zj = t.frame.torsion_joint.z();
    const auto moment = [&](const BodyMass& b) { return b.mass * g * (b.centre.z() - zj); };
    return {moment(t.frame.front),
            moment(t.frame.rear) + moment(t.tank.shell) + moment(t.tank.cargo)};
}

/// The linear system K phi = f (R5) at one tilt angle.
struct RollSystem {
    Matrix stiffness = Matrix::Zero();  ///< K [N m/rad]; positive definite where stable
    Vector moment = Vector::Zero();     ///< f: roll moments at zero roll [N m]
};

/// (R1): the axle about its roll centre; (R2): its frame half about the torsion axis.
void add_axle(const AxleTerms& a, int i, bool lifted, double alpha, double sprung_moment,
              double track, RollSystem& sys) {
    const double c = std::cos(alpha), s = std::sin(alpha);
    const int ra = axle_row(i), rs = sprung_row(i);
    const double n = a.normal_load, fy = a.lateral_load;
    double axle_moment = a.roll_centre * fy + a.unsprung_moment * s + n * a.patch_shift;
    double axle_stiffness = a.suspension_roll_stiffness - n * a.roll_centre - a.unsprung_moment * c;
    if (lifted) {
        // (R4) the low tyre carries all, so its moment N T/2 is fixed; the axle pivots about
        // that tyre, its roll centre rises by T gamma/2 - N/(2 k_z), and F_y acts further below
        axle_moment += -0.5 * n * track - fy * n / (2.0 * a.tyre_stiffness);
        axle_stiffness -= 0.5 * fy * track;
    } else {
        axle_stiffness += 0.5 * a.tyre_stiffness * track * track;  // tyre roll stiffness k_z T^2/2
    }
    sys.moment(ra) += axle_moment;
    sys.stiffness(ra, ra) += axle_stiffness;
    sys.stiffness(ra, rs) -= a.suspension_roll_stiffness;
    sys.stiffness(rs, ra) -= a.suspension_roll_stiffness;
    sys.moment(rs) += sprung_moment * s - a.roll_centre_to_hinge * a.joint_lateral;
    sys.stiffness(rs, rs) += a.suspension_roll_stiffness - sprung_moment * c +
                             a.roll_centre_to_hinge * a.joint_normal;
}

/// The truck's data the equilibrium needs, read once.
struct RollPlaneModel {
    const TruckParameters& truck;
    RollPlaneOptions options;
    std::array<double, 2> static_loads;
    std::array<double, 2> sprung;

    RollPlaneModel(const TruckParameters& t, const RollPlaneOptions& o)
        : truck(t), options(o), static_loads(static_axle_loads(t)), sprung(sprung_moments(t)) {
        check_truck_parameters(t);  // the same gate as vehicle::Truck's: loads > 0 on both axles
    }
};

/// The solution of eq. (R5) for one set of lifted wheels, and whether it is consistent with it.
struct Equilibrium {
    RollPlaneState state;
    bool consistent = true;  ///< loads of wheels in contact >= 0, lifted wheels clear
};

/// (R5) for one set of lifted wheels; `terms` receives each axle's terms.
RollSystem assemble(const RollPlaneModel& m, double alpha, const Lifted& lifted,
                    std::array<AxleTerms, 2>& terms) {
    const TruckParameters& t = m.truck;
    RollSystem sys;
    for (int i = 0; i < 2; ++i) {
        terms[i] = axle_terms(t, i, m.static_loads[i], alpha, m.options);
        add_axle(terms[i], i, lifted[i], alpha, m.sprung[i], t.track, sys);
    }
    // (R3) frame torsion between the halves
    const double kt = t.frame.torsion_stiffness;
    sys.stiffness(0, 0) += kt;
    sys.stiffness(1, 1) += kt;
    sys.stiffness(0, 1) -= kt;
    sys.stiffness(1, 0) -= kt;
    return sys;
}

struct RollAngles {
    Vector phi;   ///< frame halves, then axles [rad]
    bool stable;  ///< K positive definite
};

RollAngles roll_angles(const RollSystem& sys, bool rigid) {
    if (rigid) {
        // no suspension or torsion joints: one roll angle for all four bodies, from the sum of
        // the four equations (the joint springs cancel in it)
        const double k = sys.stiffness.sum();
        return {Vector::Constant(sys.moment.sum() / k), k > 0.0};
    }
    const Eigen::LLT<Matrix> cholesky(sys.stiffness);
    if (cholesky.info() == Eigen::Success) return {cholesky.solve(sys.moment), true};
    return {sys.stiffness.fullPivLu().solve(sys.moment), false};
}

Equilibrium solve(const RollPlaneModel& m, double alpha, const Lifted& lifted) {
    const TruckParameters& t = m.truck;
    std::array<AxleTerms, 2> terms{};
    const RollAngles r = roll_angles(assemble(m, alpha, lifted, terms), t.rigid);
    Equilibrium e;
    e.state.tilt_angle = alpha;
    e.state.lifted = lifted;
    e.state.stable = r.stable;
    for (int i = 0; i < 2; ++i) {
        const AxleTerms& a = terms[i];
        const double gamma = r.phi(axle_row(i));
        e.state.sprung_roll[i] = r.phi(sprung_row(i));
        e.state.axle_roll[i] = gamma;
        e.state.lateral_tyre_deflection[i] = a.lateral_deflection;
        // (R6): the axle's roll unloads the high wheel by k_z T gamma / 2
        const double high =
            lifted[i] ? 0.0 : 0.5 * a.normal_load - 0.5 * a.tyre_stiffness * t.track * gamma;
        e.state.high_tyre_load[i] = high;
        e.state.low_tyre_load[i] = a.normal_load - high;
        const double clearance = t.track * gamma - a.normal_load / a.tyre_stiffness;
        e.consistent = e.consistent && (lifted[i] ? clearance >= 0.0 : high >= 0.0);
    }
    return e;
}

/// High-wheel load over its axle's load: 1/2 when level, 0 at lift [-].
double load_margin(const RollPlaneState& s, int i) {
    return s.high_tyre_load[i] / (s.high_tyre_load[i] + s.low_tyre_load[i]);
}

/// The smallest angle in [from, pi/2) at which `stops(angle)` holds: a scan in 0.5 degree steps
/// (the lift conditions are monotonic in between), then bisection to 1e-10 rad.
template <class F>
double first_angle(double from, F&& stops) {
    constexpr double step = 0.5 * std::numbers::pi / 180.0;
    double lo = from;
    while (!stops(lo + step)) {
        lo += step;
        if (lo + step >= 0.5 * std::numbers::pi)
            throw Error("roll-plane model: no wheel lift below a 90 degree tilt; check the truck");
    }
    double hi = lo + step;
    while (hi - lo > 1e-10) {
        const double mid = 0.5 * (lo + hi);
        (stops(mid) ? hi : lo) = mid;
    }
    return hi;
}

}  // namespace

double rigid_tilt_angle(double half_track, double cog_height) {
    return std::atan(half_track / cog_height);
}

RollPlaneState tilt_table_state(const TruckParameters& truck, double tilt_angle,
                                const RollPlaneOptions& options) {
    const RollPlaneModel m(truck, options);
    // four sets of lifted wheels; the first consistent stable one is the equilibrium
    const std::array<Lifted, 4> sets = {Lifted{false, false}, Lifted{true, false},
                                        Lifted{false, true}, Lifted{true, true}};
    for (const Lifted& lifted : sets) {
        const Equilibrium e = solve(m, tilt_angle, lifted);
        if (e.consistent && e.state.stable) return e.state;
    }
    RollPlaneState tipped = solve(m, tilt_angle, sets[3]).state;
    tipped.stable = false;  // past the last lift no set of contacts holds the truck
    return tipped;
}

TiltTableEstimate tilt_table_estimate(const TruckParameters& truck,
                                      const RollPlaneOptions& options) {
    const RollPlaneModel m(truck, options);
    TiltTableEstimate r;
    r.rigid_static_rollover_threshold = 0.5 * truck.track / centre_of_gravity(truck).z();

    // first lift: both axles on all four wheels until one high wheel unloads
    r.first_lift_angle = first_angle(0.0, [&](double alpha) {
        const RollPlaneState s = solve(m, alpha, {false, false}).state;
        return !s.stable || load_margin(s, 0) <= 0.0 || load_margin(s, 1) <= 0.0;
    });
    const RollPlaneState first = solve(m, r.first_lift_angle, {false, false}).state;
    const int i = load_margin(first, 0) <= load_margin(first, 1) ? 0 : 1;
    r.first_lifting_axle = static_cast<Axle>(i);

    // last lift: the first axle's high wheel off, the other axle takes the extra roll moment
    Lifted lifted{};
    lifted[i] = true;
    if (!first.stable) {
        r.limited_by_instability = true;
        r.last_lift_angle = r.first_lift_angle;
    } else {
        r.last_lift_angle = first_angle(r.first_lift_angle, [&](double alpha) {
            const RollPlaneState s = solve(m, alpha, lifted).state;
            return !s.stable || load_margin(s, 1 - i) <= 0.0;
        });
        r.limited_by_instability = !solve(m, r.last_lift_angle, lifted).state.stable;
    }
    r.static_rollover_threshold = std::tan(r.last_lift_angle);
    return r;
}

}  // namespace cargodyn::vehicle
