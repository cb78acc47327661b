// The condensation at the heart of the VBI element (Yang & Wu 2001; the paper's eqs. 1-8):
// the vehicle's time-discretised equations are reduced to a relation between the contact
// forces and the wheel displacements, f_c = (S u_w - g) / (1 + alpha), so the wheel-rail contact
// enters the bridge step as N^T S N (stiffness) and N^T (g - S r) (load), with no iteration.
#pragma once

#include <Eigen/Dense>

#include "vbi_monitor/core/fem/time_integrator.h"
#include "vbi_monitor/core/vbi/vehicle_model.h"

namespace vbi {

class VehicleCondensation {
 public:
  /// Precomputes Khat_v, the factor of its body block and the Schur complement (constant for a
  /// fixed dt). Throws std::invalid_argument if the body block is not positive definite.
  VehicleCondensation(const VehicleModel& vehicle, const TimeIntegrator& integrator);

  int numWheels() const { return nw_; }
  int numBodyDofs() const { return nu_; }
  /// S = Kww - Kwu Kuu^-1 Kuw (n_wheels x n_wheels, symmetric).
  const Eigen::MatrixXd& schurComplement() const { return s_; }
  /// g = r_w - Kwu Kuu^-1 r_u for the step's right-hand side r = [r_u; r_w].
  Eigen::VectorXd loadTerm(const Eigen::VectorXd& rhs) const;
  /// The reduced vehicle DOFs q = [u; w] once the wheel displacements w are known.
  Eigen::VectorXd recover(const Eigen::VectorXd& rhs, const Eigen::VectorXd& wheel_disp) const;

 private:
  int nu_, nw_;
  Eigen::LLT<Eigen::MatrixXd> kuu_;
  Eigen::MatrixXd p_;  // Kuu^-1 Kuw
  Eigen::MatrixXd s_;
};

}  // namespace vbi
