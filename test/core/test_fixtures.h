// Vehicles and beams shared by several test files.
#pragma once

#include "vbi_monitor/core/vbi/vehicle_library.h"

namespace vbi::test {

/// A realistic passenger car (CRH-type values): 10 DOFs, 4 wheelsets.
inline RailwayCarParameters passengerCar() {
  RailwayCarParameters p;
  p.car_body_mass = 40000.0;
  p.car_body_pitch_inertia = 2.0e6;
  p.bogie_mass = 3200.0;
  p.bogie_pitch_inertia = 3200.0;
  p.wheelset_mass = 2400.0;
  p.bogie_spacing = 17.5;
  p.axle_spacing = 2.5;
  p.primary_stiffness = 1.18e6;
  p.primary_damping = 1.0e4;
  p.secondary_stiffness = 5.3e5;
  p.secondary_damping = 9.0e4;
  return p;
}

}  // namespace vbi::test
