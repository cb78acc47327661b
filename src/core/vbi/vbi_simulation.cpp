#include "vbi_monitor/core/vbi/vbi_simulation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "vbi_monitor/core/vbi/refactoring_bridge_solver.h"

namespace vbi {

namespace {
SparseMatrix effectiveMatrix(const SparseMatrix& m, const SparseMatrix& c, const SparseMatrix& k,
                             const TimeIntegrator& ti) {
  SparseMatrix e = ti.massCoefficient() * m + ti.dampingCoefficient() * c +
                   ti.stiffnessCoefficient() * k;
  e.makeCompressed();
  return e;
}

/// Height (m) of the rail under a wheel: the structure's displacement d at the wheel's row plus
/// the rail irregularity there.
double railHeight(const InterpolationRow& row, const Eigen::VectorXd& d, double irregularity) {
  return row.dot(d) + irregularity;
}
}  // namespace

VbiSimulation::VbiSimulation(StructuralModel model, int rail_line,
                             const TimeIntegrator& integrator, CouplingSolver solver,
                             double gravity, RailIrregularity irregularity)
    : model_(std::move(model)),
      rail_line_(rail_line),
      integrator_(integrator),
      gravity_(gravity),
      irregularity_(std::move(irregularity)) {
  start(solver, gravity);
}

VbiSimulation::VbiSimulation(StructuralModel model, CraigBamptonReduction reduction,
                             int rail_line, const TimeIntegrator& integrator,
                             CouplingSolver solver, double gravity, RailIrregularity irregularity)
    : model_(std::move(model)),
      reduction_(std::move(reduction)),
      rail_line_(rail_line),
      integrator_(integrator),
      gravity_(gravity),
      irregularity_(std::move(irregularity)) {
  if (reduction_->numFullDofs() != model_.numDofs()) {
    std::ostringstream os;
    os << "reduced bridge: the reduction is of " << reduction_->numFullDofs()
       << " DOFs, the model has " << model_.numDofs();
    throw std::invalid_argument(os.str());
  }
  if (rail_line >= 0 && rail_line < static_cast<int>(model_.lines().size())) {
    for (int d : model_.lineDofs(rail_line)) {
      if (reduction_->reducedIndex(d) < 0) {
        std::ostringstream os;
        os << "reduced bridge: DOF " << d << " of rail line '" << model_.lines()[rail_line].name
           << "' is not on the reduction's boundary (the rail must stay physical)";
        throw std::invalid_argument(os.str());
      }
    }
  }
  start(solver, gravity);
}

void VbiSimulation::start(CouplingSolver solver, double gravity) {
  if (rail_line_ < 0 || rail_line_ >= static_cast<int>(model_.lines().size())) {
    throw std::invalid_argument("rail line index out of range");
  }
  if (!std::isfinite(gravity) || gravity < 0.0) {
    throw std::invalid_argument("gravity must be finite and >= 0");
  }
  solver_ = makeBridgeSolver(
      effectiveMatrix(stepMass(), stepDamping(), stepStiffness(), integrator_), solver);
  const int n = static_cast<int>(stepMass().rows());
  d_ = Eigen::VectorXd::Zero(n);
  v_ = d_;
  a_ = d_;
}

const SparseMatrix& VbiSimulation::stepMass() const {
  return reduction_ ? reduction_->massMatrix() : model_.massMatrix();
}
const SparseMatrix& VbiSimulation::stepDamping() const {
  return reduction_ ? reduction_->dampingMatrix() : model_.dampingMatrix();
}
const SparseMatrix& VbiSimulation::stepStiffness() const {
  return reduction_ ? reduction_->stiffnessMatrix() : model_.stiffnessMatrix();
}

const Eigen::VectorXd& VbiSimulation::physical(const Eigen::VectorXd& x,
                                               PhysicalCache& cache) const {
  if (!reduction_) return x;
  if (cache.stamp != version_) {
    cache.x = reduction_->recover(x);
    cache.stamp = version_;
  }
  return cache.x;
}

SensorReading VbiSimulation::readPoint(const InterpolationRow& row) const {
  if (!reduction_) return {row.dot(d_), row.dot(v_), row.dot(a_)};
  return {reduction_->recover(row, d_), reduction_->recover(row, v_),
          reduction_->recover(row, a_)};
}

void VbiSimulation::setBridgeState(const Eigen::VectorXd& d, const Eigen::VectorXd& v,
                                   const Eigen::VectorXd& a) {
  if (d.size() != d_.size() || v.size() != d_.size() || a.size() != d_.size()) {
    std::ostringstream os;
    os << "setBridgeState: vector sizes (" << d.size() << ", " << v.size() << ", " << a.size()
       << ") differ from the stepped state's " << d_.size();
    throw std::invalid_argument(os.str());
  }
  d_ = d;
  v_ = v;
  a_ = a;
  ++version_;
}

InterpolationRow VbiSimulation::wheelRow(double x) const {
  const LinePoint p{rail_line_, x};
  if (!model_.contains(p)) return InterpolationRow{};
  if (reduction_) return reduction_->reduceRow(model_.interpolate(p));
  return model_.interpolate(p);
}

void VbiSimulation::locateWheels(const MovingVehicle& mv, double t,
                                 std::vector<InterpolationRow>& rows,
                                 Eigen::Ref<Eigen::VectorXd> irregularity) const {
  const int nw = mv.model.numWheels();
  for (int j = 0; j < nw; ++j) {
    const double x = mv.wheelPosition(j, t);
    rows.push_back(wheelRow(x));
    irregularity[j] = irregularity_.elevation(x);
  }
}

int VbiSimulation::addVehicle(VehicleModel vehicle, double x_front, double speed) {
  if (!(speed > 0.0) || !std::isfinite(speed)) {
    std::ostringstream os;
    os << "vehicle speed = " << speed << " m/s must be finite and > 0";
    throw std::invalid_argument(os.str());
  }
  if (!std::isfinite(x_front)) throw std::invalid_argument("vehicle position must be finite");
  vehicle.finalize();
  // The wheels' velocities and accelerations follow from the Newmark differences of their
  // constrained displacements; without algorithmic damping (alpha = 0, gamma = 1/2) the errors
  // of a wheel that carries mass alternate at the Nyquist frequency and grow without bound.
  const int nw_new = vehicle.numWheels();
  const bool dissipative = integrator_.alpha() < 0.0 || integrator_.gamma() > 0.5;
  if (!dissipative && vehicle.mass().bottomRightCorner(nw_new, nw_new).norm() > 0.0) {
    throw std::invalid_argument(
        "vehicle '" + vehicle.typeName() +
        "' has mass on a wheel in rigid contact (a wheel mass, or a rigid suspension), which "
        "Newmark average acceleration (gamma = 1/2) cannot integrate stably: use HHT-alpha "
        "(alpha -0.05, the default) or Newmark with gamma > 1/2");
  }
  Condensations cond{VehicleCondensation(vehicle, integrator_),
                     VehicleCondensation(vehicle, 0.0, 0.0, 1.0, CondensationForm::kDirect)};

  MovingVehicle mv;
  mv.id = next_id_++;
  mv.speed = speed;
  mv.x_front_start = x_front;
  mv.t_start = t_;
  mv.wheel_offsets = vehicle.wheelOffsets();
  mv.external_load = vehicle.externalLoad(gravity_);
  mv.lift_off.assign(vehicle.numWheels(), LiftOffStats{});
  mv.model = std::move(vehicle);
  restOnRail(mv, cond.rest);
  vehicles_.push_back(std::move(mv));
  condensations_.push_back(std::move(cond));
  return vehicles_.back().id;
}

void VbiSimulation::restOnRail(MovingVehicle& mv, const VehicleCondensation& rest) const {
  // Static equilibrium with the wheels on the rail as it is now: K q = f + L f_c, u_w given.
  const int nw = mv.model.numWheels();
  mv.wheel_rows.clear();
  Eigen::VectorXd r(nw);
  locateWheels(mv, t_, mv.wheel_rows, r);
  Eigen::VectorXd w(nw);
  for (int j = 0; j < nw; ++j) w[j] = railHeight(mv.wheel_rows[j], d_, r[j]);
  const Eigen::VectorXd& f = mv.external_load;
  mv.q = rest.recover(f, w);
  mv.qd = Eigen::VectorXd::Zero(mv.q.size());
  mv.qdd = mv.qd;
  mv.contact_force = (mv.model.stiffness() * mv.q - f).tail(nw);
  for (int j = 0; j < nw; ++j) mv.lift_off[j].min_force = mv.contact_force[j];
}

void VbiSimulation::placeInStaticEquilibrium(const std::vector<int>& ids) {
  // Static condensation of each vehicle onto its wheels: f_c = S w - g with the static K.
  std::vector<size_t> chosen;
  for (size_t i = 0; i < vehicles_.size(); ++i)
    for (int id : ids)
      if (vehicles_[i].id == id) chosen.push_back(i);
  int nw_total = 0;
  for (size_t i : chosen) nw_total += vehicles_[i].model.numWheels();
  if (nw_total == 0) return;
  std::vector<InterpolationRow> rows;
  Eigen::MatrixXd s_all = Eigen::MatrixXd::Zero(nw_total, nw_total);
  Eigen::VectorXd h_all(nw_total);
  int off = 0;
  for (size_t i : chosen) {
    const MovingVehicle& mv = vehicles_[i];
    const VehicleCondensation& rest = condensations_[i].rest;
    const int nw = rest.numWheels();
    const Eigen::MatrixXd& s = rest.schurComplement();
    const Eigen::VectorXd g = rest.loadTerm(mv.external_load);
    Eigen::VectorXd r(nw);
    locateWheels(mv, t_, rows, r);
    Eigen::VectorXd w0(nw);  // wheel heights on the rail as it is now
    for (int j = 0; j < nw; ++j) w0[j] = railHeight(rows[off + j], d_, r[j]);
    s_all.block(off, off, nw, nw) = s;
    h_all.segment(off, nw) = g - s * w0;
    off += nw;
  }
  // (K + N^T S N) d_s = N^T (g - S w0): the extra deflection under these vehicles.
  RefactoringBridgeSolver statics(stepStiffness());
  d_ += statics.solve(Eigen::VectorXd::Zero(d_.size()), rows, s_all, h_all);
  ++version_;
  for (size_t i : chosen) restOnRail(vehicles_[i], condensations_[i].rest);
}

bool VbiSimulation::removeVehicle(int id) {
  for (size_t i = 0; i < vehicles_.size(); ++i) {
    if (vehicles_[i].id == id) {
      vehicles_.erase(vehicles_.begin() + static_cast<long>(i));
      condensations_.erase(condensations_.begin() + static_cast<long>(i));
      return true;
    }
  }
  return false;
}

bool VbiSimulation::anyWheelOnRail() const {
  for (const auto& mv : vehicles_)
    for (int j = 0; j < mv.model.numWheels(); ++j)
      if (model_.contains({rail_line_, mv.wheelPosition(j, t_)})) return true;
  return false;
}

void VbiSimulation::resetClock(double t) {
  if (!vehicles_.empty()) throw std::logic_error("resetClock: vehicles are on the model");
  if (!std::isfinite(t) || t < 0.0) throw std::invalid_argument("resetClock: time must be finite and >= 0");
  t_ = t;
}

void VbiSimulation::step() {
  const TimeIntegrator& ti = integrator_;
  const double alpha = ti.alpha();
  const double t1 = t_ + ti.dt();

  // Bridge right-hand side from its history (no external load besides the wheels).
  ti.history(d_, v_, a_, hm_, hc_, hk_);
  rhs_b_.noalias() = stepMass() * hm_;
  rhs_b_.noalias() += stepDamping() * hc_;
  if (alpha != 0.0) rhs_b_.noalias() += stepStiffness() * hk_;

  // Vehicles: their step right-hand sides, condensed to the wheels.
  int nw_total = 0;
  for (const auto& mv : vehicles_) nw_total += mv.model.numWheels();
  rows_.clear();
  rows_.reserve(nw_total);
  s_all_.setZero(nw_total, nw_total);
  h_all_.resize(nw_total);
  g_all_.resize(nw_total);
  r_all_.resize(nw_total);
  int off = 0;
  for (size_t i = 0; i < vehicles_.size(); ++i) {
    MovingVehicle& mv = vehicles_[i];
    Condensations& c = condensations_[i];
    const VehicleCondensation& cond = c.step;
    const int nw = mv.model.numWheels();
    // HHT: the contact force at t_n enters both subsystems with weight -alpha.
    if (alpha != 0.0) {
      for (int j = 0; j < nw; ++j) mv.wheel_rows[j].scatterAdd(mv.contact_force[j], rhs_b_, alpha);
    }
    ti.history(mv.q, mv.qd, mv.qdd, c.hm, c.hc, c.hk);
    c.rhs = mv.external_load;
    c.rhs.noalias() += mv.model.mass() * c.hm;
    c.rhs.noalias() += mv.model.damping() * c.hc;
    c.rhs.noalias() += mv.model.stiffness() * c.hk;
    c.rhs.tail(nw) -= alpha * mv.contact_force;
    cond.loadTermInto(c.rhs, c.g);
    const Eigen::MatrixXd& s = cond.schurComplement();
    locateWheels(mv, t1, rows_, r_all_.segment(off, nw));
    s_all_.block(off, off, nw, nw) = s;
    g_all_.segment(off, nw) = c.g;
    h_all_.segment(off, nw) = c.g;
    h_all_.segment(off, nw).noalias() -= s * r_all_.segment(off, nw);
    off += nw;
  }

  solver_->solveInto(rhs_b_, rows_, s_all_, h_all_, d1_);
  ti.update(d1_, d_, v_, a_);
  d_.swap(d1_);
  ++version_;

  off = 0;
  for (size_t i = 0; i < vehicles_.size(); ++i) {
    MovingVehicle& mv = vehicles_[i];
    Condensations& c = condensations_[i];
    const VehicleCondensation& cond = c.step;
    const int nw = mv.model.numWheels();
    c.w.resize(nw);
    for (int j = 0; j < nw; ++j) {
      mv.wheel_rows[j] = rows_[off + j];
      c.w[j] = railHeight(rows_[off + j], d_, r_all_[off + j]);
    }
    cond.recoverInto(c.rhs, c.w, c.q1);
    c.previous_force = mv.contact_force;
    mv.contact_force.noalias() = cond.schurComplement() * c.w;
    mv.contact_force -= g_all_.segment(off, nw);
    mv.contact_force /= (1.0 + alpha);
    ti.update(c.q1, mv.q, mv.qd, mv.qdd);
    mv.q.swap(c.q1);
    for (int j = 0; j < nw; ++j) {
      LiftOffStats& lo = mv.lift_off[j];
      const double f = mv.contact_force[j];
      if (f < 0.0) {
        ++lo.tension_steps;
        if (c.previous_force[j] >= 0.0) ++lo.events;
      }
      lo.min_force = std::min(lo.min_force, f);
    }
    off += nw;
  }
  t_ = t1;
  ++steps_;
}

}  // namespace vbi
