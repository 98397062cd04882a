// Writes the MJCF model of the 17-DOF truck from its parameters, so the model a user can open in
// MuJoCo's viewer and the one the simulation runs are the same text (topology: docs/vehicle.md).
#pragma once

#include <string>

#include "cargodyn/vehicle/truck_parameters.hpp"

namespace cargodyn::vehicle {

/// The MJCF text of the truck in its static design position. Joint springs carry the suspension,
/// frame torsion and steering compliance (with reference positions chosen so the design position
/// is the static equilibrium); dampers, tyres, brakes and cargo forces are applied by Truck.
std::string make_truck_mjcf(const TruckParameters& truck);

/// Names shared between the MJCF text and vehicle::Truck.
namespace mjcf_names {
constexpr const char* tank_body = "tank";
constexpr const char* cargo_body = "cargo";
constexpr const char* rear_frame_body = "rear_frame";
constexpr const char* front_frame_body = "front_frame";
constexpr const char* front_axle_body = "front_axle";
constexpr const char* rear_axle_body = "rear_axle";
constexpr const char* steering_linkage_body = "steering_linkage";
constexpr const char* steering_joint = "steering";
constexpr const char* steering_compliance_joint = "steering_compliance";
constexpr const char* frame_torsion_joint = "frame_torsion";
}  // namespace mjcf_names

}  // namespace cargodyn::vehicle
