#include "vbi_monitor/core/vbi/vehicle_library.h"

#include <algorithm>
#include <stdexcept>

namespace vbi {

VehicleModel makeMovingForce(double load_n) {
  if (!(load_n > 0.0)) throw std::invalid_argument("moving force: load must be > 0");
  VehicleModel v("moving_force");
  v.addWheelForce(v.addWheel(0.0, 0.0), -load_n);
  v.finalize();
  return v;
}

VehicleModel makeMovingMass(double mass) {
  if (!(mass > 0.0)) throw std::invalid_argument("moving mass: mass must be > 0");
  VehicleModel v("moving_mass");
  v.addWheel(mass, 0.0);
  v.finalize();
  return v;
}

VehicleModel makeSprungMass(double mv, double mw, double kv, double cv) {
  if (!(mv > 0.0)) throw std::invalid_argument("sprung mass: body mass must be > 0");
  VehicleModel v("sprung_mass");
  const int body = v.addBody("body", mv, 0.0, 0.0);
  const int wheel = v.addWheel(mw, 0.0);
  v.addSuspensionToWheel(body, 0.0, wheel, kv, cv);
  v.finalize();
  return v;
}

VehicleModel makeSuspendedCar(double mv, double iv, double mw, const std::vector<double>& offsets,
                              double kv, double cv) {
  if (offsets.empty()) throw std::invalid_argument("suspended car: no axles");
  if (!(mv > 0.0)) throw std::invalid_argument("suspended car: body mass must be > 0");
  const double x_last = -*std::max_element(offsets.begin(), offsets.end());
  VehicleModel v(offsets.size() == 2 ? "rigid_bar" : "suspended_car");
  const int body = v.addBody("body", mv, iv, 0.5 * x_last);
  for (double o : offsets) {
    const int w = v.addWheel(mw, -o);
    v.addSuspensionToWheel(body, -o, w, kv, cv);
  }
  v.finalize();
  return v;
}

VehicleModel makeSuspendedRigidBar(double mv, double iv, double mw, double spacing, double kv,
                                   double cv) {
  if (!(spacing > 0.0)) throw std::invalid_argument("rigid bar: axle spacing must be > 0");
  return makeSuspendedCar(mv, iv, mw, {0.0, spacing}, kv, cv);
}

VehicleModel makeRailwayCar(const RailwayCarParameters& p) {
  if (!(p.axle_spacing > 0.0) || !(p.bogie_spacing > p.axle_spacing)) {
    throw std::invalid_argument("railway car: needs 0 < axle_spacing < bogie_spacing");
  }
  VehicleModel v("railway_car");
  const double a = p.axle_spacing, b = p.bogie_spacing;
  const int car = v.addBody("car_body", p.car_body_mass, p.car_body_pitch_inertia, -0.5 * (a + b));
  const double bogie_x[2] = {-0.5 * a, -b - 0.5 * a};
  for (int k = 0; k < 2; ++k) {
    const int bogie = v.addBody(k == 0 ? "front_bogie" : "rear_bogie", p.bogie_mass,
                                p.bogie_pitch_inertia, bogie_x[k]);
    v.addSuspensionToBody(car, bogie_x[k], bogie, bogie_x[k], p.secondary_stiffness,
                          p.secondary_damping);
    for (double dx : {0.5 * a, -0.5 * a}) {
      const int w = v.addWheel(p.wheelset_mass, bogie_x[k] + dx);
      v.addSuspensionToWheel(bogie, bogie_x[k] + dx, w, p.primary_stiffness, p.primary_damping);
    }
  }
  v.finalize();
  return v;
}

}  // namespace vbi
