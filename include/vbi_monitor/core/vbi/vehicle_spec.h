// A vehicle as a scenario, a train definition or a passage message describes it (its type and
// parameters), and how to build the VehicleModel from it.
#pragma once

#include <string>
#include <vector>

#include "vbi_monitor/core/vbi/vehicle_library.h"

namespace vbi {

enum class VehicleType { kMovingForce, kMovingMass, kSprungMass, kRigidBar, kSuspendedCar,
                         kRailwayCar };
/// The word used for `t` in YAML files and messages ("moving_force", ..., "railway_car").
const char* vehicleTypeName(VehicleType t);

/// Everything needed to build one vehicle; the fields used depend on `type`.
struct VehicleSpec {
  VehicleType type = VehicleType::kMovingForce;
  std::string name;
  double load = 0.0;                  ///< N, moving_force
  double mass = 0.0;                  ///< kg, moving_mass
  double body_mass = 0.0;             ///< kg
  double body_pitch_inertia = 0.0;    ///< kg m^2
  double wheel_mass = 0.0;            ///< kg
  double suspension_stiffness = 0.0;  ///< N/m, VehicleModel::kRigid for "rigid"
  double suspension_damping = 0.0;    ///< N s/m
  double axle_spacing = 0.0;          ///< m, rigid_bar
  std::vector<double> axle_offsets;   ///< m behind the leading axle, suspended_car
  RailwayCarParameters car;           ///< railway_car
  double gap = 0.0;  ///< m from the previous vehicle's last axle to this one's leading axle
};

/// Builds the vehicle; throws std::invalid_argument (from the vehicle library) on inconsistent
/// parameters.
VehicleModel buildVehicle(const VehicleSpec& spec);

}  // namespace vbi
