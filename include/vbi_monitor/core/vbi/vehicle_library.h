// The vehicle types of the VBI literature, built on VehicleModel.
#pragma once

#include <vector>

#include "vbi_monitor/core/vbi/vehicle_model.h"

namespace vbi {

/// A constant downward force P (N) moving with no inertia.
VehicleModel makeMovingForce(double load_n);
/// A point mass (kg) in permanent contact with the rail.
VehicleModel makeMovingMass(double mass_kg);
/// Body mass Mv on a suspension (kv N/m, may be VehicleModel::kRigid; cv N s/m) over a wheel Mw.
VehicleModel makeSprungMass(double body_mass, double wheel_mass, double kv, double cv);
/// Rigid bar (bounce + pitch) on two suspensions over two wheels, axle spacing in m.
VehicleModel makeSuspendedRigidBar(double body_mass, double pitch_inertia, double wheel_mass,
                                   double axle_spacing, double kv, double cv);
/// A car body (bounce + pitch) on one suspension per wheel, wheels at the given distances behind
/// the leading axle (the paper's case-study car: a suspended carriage on four rigid wheels).
VehicleModel makeSuspendedCar(double body_mass, double pitch_inertia, double wheel_mass,
                              const std::vector<double>& axle_offsets, double kv, double cv);

struct RailwayCarParameters {
  double car_body_mass = 0.0;           ///< kg
  double car_body_pitch_inertia = 0.0;  ///< kg m^2
  double bogie_mass = 0.0;              ///< kg, each
  double bogie_pitch_inertia = 0.0;     ///< kg m^2, each
  double wheelset_mass = 0.0;           ///< kg, each
  double bogie_spacing = 0.0;           ///< m, between bogie centres
  double axle_spacing = 0.0;            ///< m, within a bogie
  double primary_stiffness = 0.0;       ///< N/m per axle
  double primary_damping = 0.0;         ///< N s/m per axle
  double secondary_stiffness = 0.0;     ///< N/m per bogie
  double secondary_damping = 0.0;       ///< N s/m per bogie
};
/// Full railway car: car body bounce/pitch on secondary suspensions, two bogies with bounce/pitch
/// on primary suspensions, four wheelsets (10 DOFs).
VehicleModel makeRailwayCar(const RailwayCarParameters& p);

}  // namespace vbi
