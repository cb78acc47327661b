#include "vbi_monitor/core/vbi/vehicle_model.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vbi {

namespace {
void requireNonNegative(const std::string& what, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) {
    std::ostringstream os;
    os << what << " = " << v << " must be finite and >= 0";
    throw std::invalid_argument(os.str());
  }
}
}  // namespace

int VehicleModel::addBody(const std::string& name, double mass, double inertia, double x) {
  requireNonNegative("body '" + name + "' mass", mass);
  requireNonNegative("body '" + name + "' pitch inertia", inertia);
  Body b{name, mass, inertia, x, -1, -1};
  bodies_.push_back(b);
  finalized_ = false;
  return numBodies() - 1;
}

int VehicleModel::addWheel(double mass, double x) {
  requireNonNegative("wheel mass", mass);
  if (!(x <= 1e-12) || !std::isfinite(x)) {
    throw std::invalid_argument("wheel position must be at or behind the leading axle (x <= 0)");
  }
  wheels_.push_back({mass, x, 0.0});
  finalized_ = false;
  return numWheels() - 1;
}

void VehicleModel::addSuspensionToWheel(int upper, double xu, int wheel, double k, double c) {
  if (upper < 0 || upper >= numBodies() || wheel < 0 || wheel >= numWheels()) {
    throw std::invalid_argument("suspension: no such body or wheel");
  }
  if (!(k > 0.0)) throw std::invalid_argument("suspension stiffness must be > 0 (or rigid)");
  requireNonNegative("suspension damping", c);
  suspensions_.push_back({upper, xu, wheel, true, wheels_[wheel].x, k, c});
  finalized_ = false;
}

void VehicleModel::addSuspensionToBody(int upper, double xu, int lower, double xl, double k,
                                       double c) {
  if (upper < 0 || upper >= numBodies() || lower < 0 || lower >= numBodies() || upper == lower) {
    throw std::invalid_argument("suspension: bodies must exist and differ");
  }
  if (!(k > 0.0)) throw std::invalid_argument("suspension stiffness must be > 0 (or rigid)");
  requireNonNegative("suspension damping", c);
  suspensions_.push_back({upper, xu, lower, false, xl, k, c});
  finalized_ = false;
}

void VehicleModel::addWheelForce(int wheel, double force_up) {
  if (wheel < 0 || wheel >= numWheels() || !std::isfinite(force_up)) {
    throw std::invalid_argument("wheel force: no such wheel or force not finite");
  }
  wheels_[wheel].force += force_up;
  finalized_ = false;
}

std::vector<double> VehicleModel::wheelOffsets() const {
  std::vector<double> o;
  for (const auto& w : wheels_) o.push_back(-w.x);
  return o;
}

double VehicleModel::totalMass() const {
  double m = 0.0;
  for (const auto& b : bodies_) m += b.mass;
  for (const auto& w : wheels_) m += w.mass;
  return m;
}

double VehicleModel::totalWheelLoad(double g) const {
  double f = totalMass() * g;
  for (const auto& w : wheels_) f -= w.force;
  return f;
}

Eigen::VectorXd VehicleModel::staticWheelLoads(double g) const {
  if (!finalized_) throw std::logic_error("VehicleModel::staticWheelLoads before finalize()");
  // Wheels held at 0: the free bodies settle on their suspensions, K_ff q_f = f_f; each wheel's
  // equilibrium K_wf q_f = f_w + R_w gives the rail's reaction R_w (upwards, = compression).
  const int nf = numFreeBodyDofs(), nw = numWheels();
  const Eigen::VectorXd f = externalLoad(g);
  Eigen::VectorXd r = -f.tail(nw);
  if (nf > 0) {
    const Eigen::VectorXd qf = k_.topLeftCorner(nf, nf).ldlt().solve(f.head(nf));
    r += k_.bottomLeftCorner(nw, nf) * qf;
  }
  return r;
}

int VehicleModel::numFullBodyDofs() const {
  int n = 0;
  for (const auto& b : bodies_) n += b.inertia > 0.0 ? 2 : 1;
  return n;
}

Eigen::RowVectorXd VehicleModel::pointRow(int body, double x) const {
  Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(numFullBodyDofs() + numWheels());
  const Body& b = bodies_[body];
  r[b.bounce_dof] = 1.0;
  if (b.pitch_dof >= 0) r[b.pitch_dof] = -(x - b.x);
  return r;
}

Eigen::RowVectorXd VehicleModel::wheelRow(int wheel) const {
  Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(numFullBodyDofs() + numWheels());
  r[numFullBodyDofs() + wheel] = 1.0;
  return r;
}

void VehicleModel::finalize() {
  if (finalized_) return;
  if (wheels_.empty()) throw std::invalid_argument("vehicle '" + type_ + "' has no wheels");
  int dof = 0;
  for (auto& b : bodies_) {
    b.bounce_dof = dof++;
    b.pitch_dof = b.inertia > 0.0 ? dof++ : -1;
  }
  const int nb = numFullBodyDofs();
  const int nw = numWheels();
  const int n = nb + nw;
  Eigen::MatrixXd mf = Eigen::MatrixXd::Zero(n, n), cf = mf, kf = mf;
  full_mass_diag_ = Eigen::VectorXd::Zero(n);
  full_applied_ = Eigen::VectorXd::Zero(n);
  for (const auto& b : bodies_) {
    mf(b.bounce_dof, b.bounce_dof) = b.mass;
    full_mass_diag_[b.bounce_dof] = b.mass;
    if (b.pitch_dof >= 0) mf(b.pitch_dof, b.pitch_dof) = b.inertia;
  }
  for (int j = 0; j < nw; ++j) {
    mf(nb + j, nb + j) = wheels_[j].mass;
    full_mass_diag_[nb + j] = wheels_[j].mass;
    full_applied_[nb + j] = wheels_[j].force;
  }
  std::vector<Eigen::RowVectorXd> rigid_rows;
  for (const auto& s : suspensions_) {
    const Eigen::RowVectorXd e = pointRow(s.upper, s.x_upper) -
                                 (s.to_wheel ? wheelRow(s.lower) : pointRow(s.lower, s.x_lower));
    if (std::isinf(s.k)) {
      rigid_rows.push_back(e);
    } else {
      kf += s.k * e.transpose() * e;
    }
    cf += s.c * e.transpose() * e;
  }
  // Rigid links: constraints A u_b + B u_w = 0. Keep the wheel DOFs as coordinates; express the
  // constrained body motion through them: u_b = N_A q_free - A^+ B u_w.
  if (rigid_rows.empty()) {
    t_ = Eigen::MatrixXd::Identity(n, n);
  } else {
    Eigen::MatrixXd con(rigid_rows.size(), n);
    for (size_t i = 0; i < rigid_rows.size(); ++i) con.row(i) = rigid_rows[i];
    const Eigen::MatrixXd a = con.leftCols(nb);
    const Eigen::MatrixXd bw = con.rightCols(nw);
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(a);
    if (cod.rank() < static_cast<Eigen::Index>(rigid_rows.size())) {
      throw std::invalid_argument("vehicle '" + type_ +
                                  "': rigid suspensions over-constrain the bodies");
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
    Eigen::MatrixXd null_a = lu.kernel();
    if (lu.rank() == nb) null_a.resize(nb, 0);
    const int nf = static_cast<int>(null_a.cols());
    t_ = Eigen::MatrixXd::Zero(n, nf + nw);
    t_.topLeftCorner(nb, nf) = null_a;
    t_.topRightCorner(nb, nw) = -cod.solve(bw);
    t_.bottomRightCorner(nw, nw).setIdentity();
  }
  m_ = t_.transpose() * mf * t_;
  c_ = t_.transpose() * cf * t_;
  k_ = t_.transpose() * kf * t_;
  // The body DOFs must be restrained by the suspensions (else no static equilibrium).
  const int nf = numFreeBodyDofs();
  if (nf > 0) {
    Eigen::FullPivLU<Eigen::MatrixXd> kuu(k_.topLeftCorner(nf, nf));
    if (kuu.rank() < nf) {
      throw std::invalid_argument("vehicle '" + type_ +
                                  "': a body is not restrained by its suspensions");
    }
  }
  finalized_ = true;
}

Eigen::VectorXd VehicleModel::externalLoad(double g) const {
  if (!finalized_) throw std::logic_error("VehicleModel::externalLoad before finalize()");
  return t_.transpose() * (full_applied_ - g * full_mass_diag_);
}

std::vector<std::string> VehicleModel::fullDofNames() const {
  std::vector<std::string> names;
  for (const auto& b : bodies_) {
    names.push_back(b.name + ".bounce");
    if (b.inertia > 0.0) names.push_back(b.name + ".pitch");
  }
  for (int j = 0; j < numWheels(); ++j) names.push_back("wheel" + std::to_string(j));
  return names;
}

}  // namespace vbi
