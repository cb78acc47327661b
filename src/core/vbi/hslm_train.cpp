#include "vbi_monitor/core/vbi/hslm_train.h"

#include <stdexcept>
#include <string>

namespace vbi {

HslmAParameters hslmAParameters(int k) {
  // EN 1991-2 Table E.4: N, D (m), d (m), P (kN).
  static const double kTable[10][4] = {
      {18, 18, 2.0, 170}, {17, 19, 3.5, 200}, {16, 20, 2.0, 180}, {15, 21, 3.0, 190},
      {14, 22, 2.0, 170}, {13, 23, 2.0, 180}, {13, 24, 2.0, 190}, {12, 25, 2.5, 190},
      {11, 26, 2.0, 210}, {11, 27, 2.0, 210}};
  if (k < 1 || k > 10) {
    throw std::invalid_argument("HSLM-A train number " + std::to_string(k) +
                                " out of range: accepted 1..10 (A1..A10)");
  }
  const double* r = kTable[k - 1];
  return {static_cast<int>(r[0]), r[1], r[2], r[3] * 1e3};
}

std::vector<double> hslmAAxleOffsets(int k) {
  const HslmAParameters p = hslmAParameters(k);
  const double d = p.bogie_axle_spacing, big_d = p.coach_length;
  // Power car (bogies 3 m, 11 m apart) and the end coach's outer bogie.
  const std::vector<double> lead{0.0, 3.0, 14.0, 17.0, 20.525, 20.525 + d};
  const double s0 = 18.7625 + big_d - 0.5 * d;
  const double total = 2.0 * s0 + p.coaches * big_d + d;
  std::vector<double> x = lead;
  for (int i = 0; i <= p.coaches; ++i) {
    x.push_back(s0 + i * big_d);
    x.push_back(s0 + i * big_d + d);
  }
  for (auto it = lead.rbegin(); it != lead.rend(); ++it) x.push_back(total - *it);
  return x;
}

std::vector<VehicleSpec> hslmA(int k) {
  const HslmAParameters p = hslmAParameters(k);
  const std::vector<double> x = hslmAAxleOffsets(k);
  std::vector<VehicleSpec> train;
  for (size_t i = 0; i < x.size(); ++i) {
    VehicleSpec v;
    v.type = VehicleType::kMovingForce;
    v.name = "A" + std::to_string(k) + ".axle" + std::to_string(i + 1);
    v.load = p.axle_load;
    v.gap = i == 0 ? 0.0 : x[i] - x[i - 1];
    train.push_back(v);
  }
  return train;
}

}  // namespace vbi
