// The liquid as an equivalent mechanical model (docs/models/reduced_cargo.md): per compartment,
// the first sloshing modes along and across the tank as spring-masses moving in the tank frame
// under its acceleration and rotation (roll and pitch enter through the rotated gravity), on top
// of the settled liquid's rigid twin. Parameters from linear theory (sloshing_theory.hpp) or
// fitted from a particle run (cargodyn fit-reduced).
#pragma once

#include "cargodyn/cargo/reduced_cargo_model.hpp"
#include "cargodyn/cargo/sloshing_theory.hpp"

#include <string>
#include <vector>

namespace cargodyn::cargo {

/// One compartment's liquid.
struct SloshCompartment {
    Vec3 centre = Vec3::Zero();     ///< settled centre of gravity [m, tank frame]
    double mass = 0.0;              ///< [kg]
    std::vector<SloshMode> along;   ///< modes moving along the tank x axis
    std::vector<SloshMode> across;  ///< modes moving along the tank y axis
    std::string source;             ///< where the modes come from ("theory: box", "fitted: <file>")

    bool operator==(const SloshCompartment&) const = default;
};

class ReducedLiquidModel final : public ReducedCargoModel {
public:
    /// `twin`: the whole settled cargo (its mass must be the compartments' sum); `tank` for
    /// tank.vtp. Throws SimulationError for a mode with w <= 0, m < 0, zeta < 0 or a compartment
    /// whose modes move more mass than it has. `inertia_change` [kg m^2, tank axes]: the
    /// liquid's moments of inertia about x, y, z through its centre less the frozen twin's
    /// (<= 0: a liquid does not turn with its tank); the model's wrench then has
    /// -diag(change) alpha, as the twin keeps the frozen inertia (a rigid body's inertia must
    /// satisfy the triangle inequality, a liquid's need not).
    ReducedLiquidModel(const CargoProperties& twin, std::vector<SloshCompartment> compartments,
                       geometry::TriangleMesh tank, Vec3 gravity_world = Vec3(0.0, 0.0, -standard_gravity),
                       Vec3 inertia_change = Vec3::Zero());

    std::unique_ptr<CargoModel> clone() const override;
    std::string kind() const override { return "reduced liquid"; }
    std::string label() const override;
    /// The modes' kinetic energy relative to the tank [J].
    double kinetic_energy() const override;
    /// The energy of the modes in the tank frame: kinetic, spring and the potential of a constant
    /// specific force `f` [m/s^2, tank axes] (for a tank that does not rotate, what is conserved
    /// without damping) [J].
    double mode_energy(const Vec3& f) const;
    /// The modal displacements, compartment by compartment, along modes then across [m].
    std::vector<double> displacements() const;
    std::vector<CargoColumn> columns() const override;
    void sample(std::vector<double>& row) const override;

    const std::vector<SloshCompartment>& compartments() const { return compartments_; }

private:
    /// One mode as the integration sees it.
    struct Element {
        Vec3 rest;           ///< the mass's rest position [m, tank frame]
        Vec3 axis;           ///< its direction of motion (x or y) [tank frame]
        double mass, omega, zeta;
        double q = 0.0, v = 0.0;  ///< displacement [m] and velocity [m/s] along the axis
    };
    /// The element's relative acceleration [m/s^2] at (q, v) under `loads`.
    static double acceleration(const Element& e, double q, double v, const FrameLoads& loads);

    void step(double h, const FrameLoads& begin, const FrameLoads& end) override;
    Wrench extra_wrench(const FrameLoads& loads) const override;
    Vec3 moment_of_displacement() const override;
    std::vector<double> element_state() const override;
    void set_element_state(std::span<const double> state) override;
    void add_model_summary(io::JsonValue& reduced) const override;

    std::vector<SloshCompartment> compartments_;
    std::vector<Element> elements_;
    Vec3 inertia_change_;  ///< [kg m^2, tank axes]
};

/// The longest sub-step the modes allow: 1/50 of the shortest period, at most 1 ms.
double liquid_max_step(const std::vector<SloshCompartment>& compartments);

}  // namespace cargodyn::cargo
