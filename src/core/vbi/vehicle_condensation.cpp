#include "vbi_monitor/core/vbi/vehicle_condensation.h"

#include <stdexcept>

namespace vbi {

VehicleCondensation::VehicleCondensation(const VehicleModel& v, const TimeIntegrator& ti)
    : nu_(v.numFreeBodyDofs()), nw_(v.numWheels()) {
  const Eigen::MatrixXd khat = ti.massCoefficient() * v.mass() +
                               ti.dampingCoefficient() * v.damping() +
                               ti.stiffnessCoefficient() * v.stiffness();
  const Eigen::MatrixXd kww = khat.bottomRightCorner(nw_, nw_);
  if (nu_ == 0) {
    kuu_.compute(Eigen::MatrixXd(0, 0));  // an empty but computed factor (copyable, no UB)
    p_.resize(0, nw_);
    s_ = kww;
    return;
  }
  kuu_.compute(khat.topLeftCorner(nu_, nu_));
  if (kuu_.info() != Eigen::Success) {
    throw std::invalid_argument("vehicle '" + v.typeName() +
                                "': effective body matrix is not positive definite");
  }
  p_ = kuu_.solve(khat.topRightCorner(nu_, nw_));
  s_ = kww - khat.bottomLeftCorner(nw_, nu_) * p_;
  s_ = 0.5 * (s_ + s_.transpose()).eval();
}

Eigen::VectorXd VehicleCondensation::loadTerm(const Eigen::VectorXd& rhs) const {
  if (nu_ == 0) return rhs;
  return rhs.tail(nw_) - p_.transpose() * rhs.head(nu_);
}

Eigen::VectorXd VehicleCondensation::recover(const Eigen::VectorXd& rhs,
                                             const Eigen::VectorXd& w) const {
  Eigen::VectorXd q(nu_ + nw_);
  if (nu_ > 0) q.head(nu_) = kuu_.solve(rhs.head(nu_)) - p_ * w;
  q.tail(nw_) = w;
  return q;
}

}  // namespace vbi
