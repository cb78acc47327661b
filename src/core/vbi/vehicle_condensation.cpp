#include "vbi_monitor/core/vbi/vehicle_condensation.h"

#include <sstream>
#include <stdexcept>

namespace vbi {

VehicleCondensation::VehicleCondensation(const VehicleModel& v, const TimeIntegrator& ti)
    : VehicleCondensation(v, ti.massCoefficient(), ti.dampingCoefficient(),
                          ti.stiffnessCoefficient(), CondensationForm::kProjected) {}

VehicleCondensation::VehicleCondensation(const VehicleModel& v, double a, double b, double c,
                                         CondensationForm form)
    : nu_(v.numFreeBodyDofs()),
      nw_(v.numWheels()),
      form_(form),
      khat_(a * v.mass() + b * v.damping() + c * v.stiffness()) {
  const Eigen::MatrixXd kww = khat_.bottomRightCorner(nw_, nw_);
  mass_uw_ = v.mass().topRightCorner(nu_, nw_);
  damping_uw_ = v.damping().topRightCorner(nu_, nw_);
  sm_ = v.mass().bottomRightCorner(nw_, nw_);
  sc_ = v.damping().bottomRightCorner(nw_, nw_);
  if (nu_ == 0) {
    kuu_.compute(Eigen::MatrixXd(0, 0));  // an empty but computed factor (copyable, no UB)
    p_.resize(0, nw_);
    s_ = kww;
    return;
  }
  kuu_.compute(khat_.topLeftCorner(nu_, nu_));
  if (kuu_.info() != Eigen::Success) {
    std::ostringstream os;
    os << "vehicle '" << v.typeName() << "': effective body matrix (" << a << " M + " << b
       << " C + " << c << " K) is not positive definite";
    throw std::invalid_argument(os.str());
  }
  p_ = kuu_.solve(khat_.topRightCorner(nu_, nw_));
  s_ = kww - khat_.bottomLeftCorner(nw_, nu_) * p_;
  sm_ -= p_.transpose() * mass_uw_;
  sc_ -= p_.transpose() * damping_uw_;
  if (form_ == CondensationForm::kProjected) s_ = 0.5 * (s_ + s_.transpose()).eval();
}

Eigen::VectorXd VehicleCondensation::loadTerm(const Eigen::VectorXd& rhs) const {
  Eigen::VectorXd g;
  loadTermInto(rhs, g);
  return g;
}

void VehicleCondensation::loadTermInto(const Eigen::VectorXd& rhs, Eigen::VectorXd& g) const {
  g = rhs.tail(nw_);
  if (nu_ == 0) return;
  if (form_ == CondensationForm::kProjected) {
    g.noalias() -= p_.transpose() * rhs.head(nu_);
    return;
  }
  g -= khat_.bottomLeftCorner(nw_, nu_) * kuu_.solve(rhs.head(nu_));
}

Eigen::VectorXd VehicleCondensation::recover(const Eigen::VectorXd& rhs,
                                             const Eigen::VectorXd& w) const {
  Eigen::VectorXd q;
  recoverInto(rhs, w, q);
  return q;
}

void VehicleCondensation::recoverInto(const Eigen::VectorXd& rhs, const Eigen::VectorXd& w,
                                      Eigen::VectorXd& q) const {
  q.resize(nu_ + nw_);
  if (nu_ > 0) {
    if (form_ == CondensationForm::kProjected) {
      q.head(nu_) = rhs.head(nu_);
      kuu_.solveInPlace(q.head(nu_));
      q.head(nu_).noalias() -= p_ * w;
    } else {
      q.head(nu_) = kuu_.solve(rhs.head(nu_) - khat_.topRightCorner(nu_, nw_) * w);
    }
  }
  q.tail(nw_) = w;
}

}  // namespace vbi
