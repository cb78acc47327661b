// Virtual sensors: vertical response of the structure at a point of a line.
#pragma once

#include <string>

#include "vbi_monitor/core/fem/structural_model.h"

namespace vbi {

struct SensorReading {
  double displacement = 0.0;  ///< m, positive up
  double velocity = 0.0;      ///< m/s
  double acceleration = 0.0;  ///< m/s^2 (gravity excluded)
};

/// A point on a line, interpolated with the element's Hermitian shape functions.
class SensorPoint {
 public:
  SensorPoint(std::string name, const StructuralModel& model, const LinePoint& at);
  const std::string& name() const { return name_; }
  const LinePoint& location() const { return at_; }
  /// Its row on the model's DOFs (VbiSimulation::readPoint reads it from a reduced bridge too).
  const InterpolationRow& row() const { return row_; }
  SensorReading read(const Eigen::VectorXd& d, const Eigen::VectorXd& v,
                     const Eigen::VectorXd& a) const {
    return {row_.dot(d), row_.dot(v), row_.dot(a)};
  }

 private:
  std::string name_;
  LinePoint at_;
  InterpolationRow row_;
};

}  // namespace vbi
