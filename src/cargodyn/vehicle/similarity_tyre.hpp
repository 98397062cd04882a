// Similarity tyre: Magic-Formula pure-slip reference curves at a reference load and friction,
// scaled in load and friction and combined through normalised slip (Pacejka & Sharp 1991, VSD 20;
// Pacejka, Tire and Vehicle Dynamics, sec. 4.3.2), with first-order relaxation (sec. 7.2) and
// low-speed damping (sec. 8.6). Formulas and parameters: docs/models/similarity_tyre.md.
#pragma once

#include "cargodyn/vehicle/truck_parameters.hpp"
#include "cargodyn/vehicle/tyre_model.hpp"

namespace cargodyn::vehicle {

class SimilarityTyre final : public TyreModel {
public:
    static constexpr const char* keyword = "similarity";

    explicit SimilarityTyre(const SimilarityTyreParameters& parameters);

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

    const SimilarityTyreParameters& parameters() const { return p_; }

private:
    SimilarityTyreParameters p_;
    double bx_, by_;               // Magic Formula stiffness factors B [-], [1/rad]
    double peak_slip_ratio_;       // kappa at the peak of F_x0 [-]
    double peak_slip_angle_;       // alpha at the peak of F_y0 [rad]
    // transient state: tread deflections of the relaxation model (sec. 7.2)
    double deflection_x_ = 0.0;    // [m]; kappa' = deflection_x / sigma_kappa
    double deflection_y_ = 0.0;    // [m]; tan alpha' = deflection_y / sigma_alpha
};

}  // namespace cargodyn::vehicle
