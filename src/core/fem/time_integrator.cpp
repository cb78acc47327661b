#include "vbi_monitor/core/fem/time_integrator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vbi {

TimeIntegrator::TimeIntegrator(double dt, double alpha, double beta, double gamma)
    : dt_(dt), alpha_(alpha), beta_(beta), gamma_(gamma) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    std::ostringstream os;
    os << "time step dt = " << dt << " s must be finite and > 0";
    throw std::invalid_argument(os.str());
  }
  if (!(alpha >= -1.0 / 3.0 - 1e-12 && alpha <= 0.0)) {
    std::ostringstream os;
    os << "HHT alpha = " << alpha << " must be in [-1/3, 0]";
    throw std::invalid_argument(os.str());
  }
  if (!(beta > 0.0) || !(gamma >= 0.5) || !(beta >= 0.25 * gamma)) {
    std::ostringstream os;
    os << "Newmark beta = " << beta << ", gamma = " << gamma
       << " must satisfy gamma >= 1/2 and beta >= gamma/4 (unconditional stability)";
    throw std::invalid_argument(os.str());
  }
  a0_ = 1.0 / (beta * dt * dt);
  a1_ = gamma / (beta * dt);
  a2_ = 1.0 / (beta * dt);
  a3_ = 1.0 / (2.0 * beta) - 1.0;
  a4_ = 1.0 - gamma / beta;
  a5_ = dt * (1.0 - gamma / (2.0 * beta));
}

TimeIntegrator TimeIntegrator::newmark(double dt, double beta, double gamma) {
  return TimeIntegrator(dt, 0.0, beta, gamma);
}

TimeIntegrator TimeIntegrator::hhtAlpha(double dt, double alpha) {
  return TimeIntegrator(dt, alpha, 0.25 * (1.0 - alpha) * (1.0 - alpha), 0.5 - alpha);
}

std::string TimeIntegrator::describe() const {
  std::ostringstream os;
  if (alpha_ == 0.0) {
    os << "Newmark (beta " << beta_ << ", gamma " << gamma_ << ")";
  } else {
    os << "HHT-alpha (alpha " << alpha_ << ")";
  }
  os << ", dt " << dt_ << " s";
  return os.str();
}

}  // namespace vbi
