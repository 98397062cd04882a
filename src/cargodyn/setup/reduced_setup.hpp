// From a scenario and its settled particle cargo to the reduced model of that cargo
// (docs/models/reduced_cargo.md): each compartment's share of the settled particles gives its
// mass, centre of gravity and fill depth; the tank's shape and the scenario's [cargo.reduced]
// give the modes (theory or fitted) or the bed's parameters.
#pragma once

#include "cargodyn/cargo/cargo_model.hpp"
#include "cargodyn/cargo/reduced_granular_model.hpp"
#include "cargodyn/cargo/reduced_liquid_model.hpp"
#include "cargodyn/scenario/scenario.hpp"

#include <memory>
#include <vector>

namespace cargodyn::setup {

/// One compartment's share of a settled particle cargo.
struct CompartmentShare {
    double mass = 0.0;           ///< [kg]
    Vec3 centre = Vec3::Zero();  ///< centre of gravity [m, tank frame]
};

/// The settled cargo's particles shared out by compartment (by the compartments' extent along
/// x), in the order of geometry::compartments. Throws SimulationError for a model that has no
/// particles (a rigid or remote one).
std::vector<CompartmentShare> compartment_shares(const cargo::CargoModel& settled);

/// The liquid's compartments with their modes: theory for a box or a cylinder, the fitted
/// file's where it has them. Throws ScenarioError where neither gives a direction's modes (an
/// STL tank without a fit, a cylinder filled beyond the Ritz table).
/// `extrapolate`: a fit's starting guess, the cylinder's table extended beyond h/D 0.2-0.8 and an
/// STL compartment taken as the box of its bounds (its depth from the settled centre).
std::vector<cargo::SloshCompartment> slosh_compartments(const scenario::Scenario& s,
                                                        const cargo::CargoModel& settled, bool extrapolate = false);

/// The bed's compartments (box or cylinder; an STL tank has no reduced granular model).
std::vector<cargo::HeapCompartment> heap_compartments(const scenario::Scenario& s,
                                                      const cargo::CargoModel& settled);

/// The reduced model of the settled cargo, granular or liquid as it settled.
std::unique_ptr<cargo::CargoModel> make_reduced_model(const scenario::Scenario& s,
                                                      const cargo::CargoModel& settled);

}  // namespace cargodyn::setup
