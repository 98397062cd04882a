// Similarity tyre: Magic-Formula pure-slip reference curves at a reference load and friction,
// scaled in load and friction and combined through normalised slip (Pacejka & Sharp 1991, VSD 20;
// Pacejka, Tire and Vehicle Dynamics, sec. 4.3.2), with first-order relaxation (sec. 7.2) and
// low-speed damping (sec. 8.6). Formulas and parameters: docs/models/similarity_tyre.md.
#pragma once

#include <array>

#include "cargodyn/core/model_parameter.hpp"
#include "cargodyn/vehicle/tyre_model.hpp"

namespace cargodyn::vehicle {

class SimilarityTyre final : public TyreModel {
public:
    static constexpr const char* keyword = "similarity";

    /// Pure-slip reference curves and scalings (docs/models/similarity_tyre.md).
    struct Parameters {
        double reference_load = 35000.0;            ///< F_z0 of the reference curves [N]
        double reference_friction = 0.8;            ///< mu_0 of the reference curves [-]
        double longitudinal_stiffness = 4.2e5;      ///< C_Fkappa0 = dF_x/dkappa at F_z0 [N]
        double longitudinal_shape = 1.45;           ///< Magic Formula C_x [-]
        double longitudinal_curvature = 0.0;        ///< Magic Formula E_x [-]
        double cornering_stiffness = 1.6e5;         ///< C_Falpha0 = dF_y/dalpha at F_z0 [N/rad]
        double lateral_shape = 1.3;                 ///< Magic Formula C_y [-]
        double lateral_curvature = -0.5;            ///< Magic Formula E_y [-]
        double cornering_stiffness_exponent = 0.8;  ///< C_Falpha(F_z) = C_Falpha0 (F_z/F_z0)^q [-]
        double longitudinal_relaxation_length = 0.3;  ///< sigma_kappa [m]
        double lateral_relaxation_length = 0.6;       ///< sigma_alpha [m]
        double pneumatic_trail = 0.05;                ///< at zero slip [m]
        double rolling_resistance = 0.006;            ///< f_r: rolling-resistance force / F_z [-]
        double low_speed_damping = 2.0e4;  ///< slip-velocity damping below the threshold [N s/m]
        double low_speed_threshold = 1.0;  ///< speed below which that damping fades in [m/s]
    };
    /// The keys of [<axle>.tyre.similarity] in the vehicle file, as the reader walks them.
    static constexpr std::array<NumberParameter<Parameters>, 15> parameters = {{
        {.key = "reference_load", .member = &Parameters::reference_load, .unit = "N",
         .required = true},
        {.key = "reference_friction", .member = &Parameters::reference_friction, .max = 3.0,
         .required = true},
        {.key = "longitudinal_stiffness", .member = &Parameters::longitudinal_stiffness,
         .unit = "N", .required = true},
        {.key = "longitudinal_shape", .member = &Parameters::longitudinal_shape, .min = 1.0,
         .max = 2.0, .max_open = true},
        {.key = "longitudinal_curvature", .member = &Parameters::longitudinal_curvature,
         .min = -10.0, .max = 1.0, .min_open = false, .max_open = true},
        {.key = "cornering_stiffness", .member = &Parameters::cornering_stiffness,
         .unit = "N/rad", .required = true},
        {.key = "lateral_shape", .member = &Parameters::lateral_shape, .min = 1.0, .max = 2.0,
         .max_open = true},
        {.key = "lateral_curvature", .member = &Parameters::lateral_curvature, .min = -10.0,
         .max = 1.0, .min_open = false, .max_open = true},
        {.key = "cornering_stiffness_exponent", .member = &Parameters::cornering_stiffness_exponent,
         .max = 1.5, .min_open = false},
        {.key = "longitudinal_relaxation_length",
         .member = &Parameters::longitudinal_relaxation_length, .unit = "m", .required = true},
        {.key = "lateral_relaxation_length", .member = &Parameters::lateral_relaxation_length,
         .unit = "m", .required = true},
        {.key = "pneumatic_trail", .member = &Parameters::pneumatic_trail, .unit = "m",
         .max = 0.5, .min_open = false},
        {.key = "rolling_resistance", .member = &Parameters::rolling_resistance, .max = 0.1,
         .min_open = false},
        {.key = "low_speed_damping", .member = &Parameters::low_speed_damping, .unit = "N s/m",
         .min_open = false},
        {.key = "low_speed_threshold", .member = &Parameters::low_speed_threshold,
         .unit = "m/s"},
    }};

    explicit SimilarityTyre(const Parameters& parameters);

    /// The tyre with a tread `factor` times stiffer sideways: the lateral relaxation length
    /// divided by it, so that the lateral tread spring C_Falpha/sigma_alpha is stiffer and the
    /// cornering stiffness unchanged (make_rigid). Not the longitudinal one: against the wheel's
    /// spin inertia it would be stiffer than the explicit step allows (omega dt = 0.9 at 100x).
    static Parameters stiffened(Parameters p, double factor) {
        p.lateral_relaxation_length /= factor;
        return p;
    }

    /// Reference curve F_x0(kappa) at F_z0 and mu_0 (Magic Formula) [N].
    double reference_longitudinal_force(double slip_ratio) const;
    /// Reference curve F_y0(alpha) at F_z0 and mu_0 (Magic Formula) [N].
    double reference_lateral_force(double slip_angle) const;
    /// Cornering stiffness at load F_z: C_Falpha0 (F_z/F_z0)^q [N/rad].
    double cornering_stiffness(double normal_load) const;
    /// Longitudinal slip stiffness at load F_z: C_Fkappa0 F_z/F_z0 [N].
    double longitudinal_stiffness(double normal_load) const;

    /// Steady-state forces at slip ratio kappa [-], slip angle alpha [rad], load [N], friction.
    /// Similarity scaling and normalised-slip combination, eq. (1)-(4) of the model page.
    TyreForces steady_forces(double slip_ratio, double slip_angle, double normal_load,
                             double friction) const;

    TyreForces forces(const ContactKinematics& kinematics, double normal_load) const override;
    void advance(const ContactKinematics& kinematics, double dt) override;
    void reset(const ContactKinematics& kinematics) override;
    std::unique_ptr<TyreModel> clone() const override;

private:
    Parameters p_;
    double bx_, by_;               // Magic Formula stiffness factors B [-], [1/rad]
    double peak_slip_ratio_;       // kappa at the peak of F_x0 [-]
    double peak_slip_angle_;       // alpha at the peak of F_y0 [rad]
    // transient state: tread deflections of the relaxation model (sec. 7.2)
    double deflection_x_ = 0.0;    // [m]; kappa' = deflection_x / sigma_kappa
    double deflection_y_ = 0.0;    // [m]; tan alpha' = deflection_y / sigma_alpha
};

}  // namespace cargodyn::vehicle
