// What the vehicle-bridge coupling needs of a bridge model, whatever its elements: the assembled
// sparse M, C, K on the free DOFs and, on the lines the wheels run on (rails), the rows that
// interpolate the vertical displacement from those DOFs. The vertical-plane StructuralModel and
// the three-dimensional SolidBridgeModel both are one.
#pragma once

#include <Eigen/Sparse>
#include <array>

#include "vbi_monitor/core/fem/beam_element.h"

namespace vbi {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// A point on a line: line index and coordinate x (m) in the line's own frame (the global
/// longitudinal coordinate, which all lines share).
struct LinePoint {
  int line = 0;
  double x = 0.0;
};

/// Weights that interpolate a field (w, dw/dx or d2w/dx2) at a point from the reduced DOFs:
/// value = sum_k weight[k] * u[dof[k]]; dof[k] < 0 marks a constrained (zero) DOF.
struct InterpolationRow {
  std::array<int, 4> dof{{-1, -1, -1, -1}};
  Vector4 weight = Vector4::Zero();
  double dot(const Eigen::VectorXd& u) const {
    double s = 0.0;
    for (int k = 0; k < 4; ++k) {
      if (dof[k] >= 0) s += weight[k] * u[dof[k]];
    }
    return s;
  }
  /// Adds scale N^T value to v: v[dof[k]] += (scale * weight[k]) * value for the free DOFs (the
  /// product in that order, so a scaled load keeps the rounding of scale * N^T).
  void scatterAdd(double value, Eigen::VectorXd& v, double scale = 1.0) const {
    for (int k = 0; k < 4; ++k) {
      if (dof[k] >= 0) v[dof[k]] += scale * weight[k] * value;
    }
  }
};

/// An assembled bridge model as the coupling sees it. Lines are numbered from 0 to
/// numLines() - 1; a wheel runs on one of them.
class RailBridgeModel {
 public:
  virtual ~RailBridgeModel() = default;
  /// Number of free DOFs (the size of M, C, K).
  virtual int numDofs() const = 0;
  virtual const SparseMatrix& massMatrix() const = 0;
  virtual const SparseMatrix& dampingMatrix() const = 0;
  virtual const SparseMatrix& stiffnessMatrix() const = 0;
  virtual int numLines() const = 0;
  /// True if p lies on its line (x within the line's extent).
  virtual bool contains(const LinePoint& p) const = 0;
  /// Interpolation of the vertical displacement w (derivative 0), dw/dx (1) or d2w/dx2 (2) at a
  /// point on a line; throws std::out_of_range off the line.
  virtual InterpolationRow interpolate(const LinePoint& p, int derivative = 0) const = 0;

 protected:
  RailBridgeModel() = default;
  RailBridgeModel(const RailBridgeModel&) = default;
  RailBridgeModel(RailBridgeModel&&) = default;
  RailBridgeModel& operator=(const RailBridgeModel&) = default;
  RailBridgeModel& operator=(RailBridgeModel&&) = default;
};

}  // namespace vbi
