#include "vbi_monitor/core/vbi/vehicle_spec.h"

#include <stdexcept>

namespace vbi {

const char* vehicleTypeName(VehicleType t) {
  switch (t) {
    case VehicleType::kMovingForce: return "moving_force";
    case VehicleType::kMovingMass: return "moving_mass";
    case VehicleType::kSprungMass: return "sprung_mass";
    case VehicleType::kRigidBar: return "rigid_bar";
    case VehicleType::kSuspendedCar: return "suspended_car";
    case VehicleType::kRailwayCar: return "railway_car";
  }
  return "unknown";
}

VehicleModel buildVehicle(const VehicleSpec& s) {
  switch (s.type) {
    case VehicleType::kMovingForce: return makeMovingForce(s.load);
    case VehicleType::kMovingMass: return makeMovingMass(s.mass);
    case VehicleType::kSprungMass:
      return makeSprungMass(s.body_mass, s.wheel_mass, s.suspension_stiffness,
                            s.suspension_damping);
    case VehicleType::kRigidBar:
      return makeSuspendedRigidBar(s.body_mass, s.body_pitch_inertia, s.wheel_mass,
                                   s.axle_spacing, s.suspension_stiffness, s.suspension_damping);
    case VehicleType::kSuspendedCar:
      return makeSuspendedCar(s.body_mass, s.body_pitch_inertia, s.wheel_mass, s.axle_offsets,
                              s.suspension_stiffness, s.suspension_damping);
    case VehicleType::kRailwayCar: return makeRailwayCar(s.car);
  }
  throw std::invalid_argument("unknown vehicle type");
}

}  // namespace vbi
