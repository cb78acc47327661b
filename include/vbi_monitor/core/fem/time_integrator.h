// Newmark-beta and HHT-alpha constants and update formulas, shared by bridge and vehicles so
// both subsystems are discretised by the same scheme (a condition of the VBI condensation).
#pragma once

#include <Eigen/Core>
#include <string>

namespace vbi {

/// HHT-alpha (Hilber-Hughes-Taylor), alpha in [-1/3, 0]:
///   M a_{n+1} + (1+alpha)(C v_{n+1} + K d_{n+1}) - alpha (C v_n + K d_n)
///     = (1+alpha) F_{n+1} - alpha F_n,
/// with the Newmark updates for d and v. alpha = 0 gives Newmark; HHT sets
/// beta = (1 - alpha)^2 / 4, gamma = 1/2 - alpha (second order, unconditionally stable).
class TimeIntegrator {
 public:
  /// Newmark with (beta, gamma); average acceleration is (1/4, 1/2).
  static TimeIntegrator newmark(double dt, double beta = 0.25, double gamma = 0.5);
  /// HHT-alpha; the paper (and ABAQUS) default alpha = -0.05.
  static TimeIntegrator hhtAlpha(double dt, double alpha = -0.05);

  double dt() const { return dt_; }
  double alpha() const { return alpha_; }
  double beta() const { return beta_; }
  double gamma() const { return gamma_; }
  std::string describe() const;

  /// Khat = cM M + cC C + cK K.
  double massCoefficient() const { return a0_; }
  double dampingCoefficient() const { return (1.0 + alpha_) * a1_; }
  double stiffnessCoefficient() const { return 1.0 + alpha_; }

  /// History vectors: rhs = load + M hM + C hC + K hK, where load = (1+alpha)F_{n+1} - alpha F_n.
  template <class V>
  void history(const V& d, const V& v, const V& a, Eigen::VectorXd& h_m, Eigen::VectorXd& h_c,
               Eigen::VectorXd& h_k) const {
    h_m = a0_ * d + a2_ * v + a3_ * a;
    h_c = (1.0 + alpha_) * (a1_ * d - a4_ * v - a5_ * a) + alpha_ * v;
    h_k = alpha_ * d;
  }

  /// The same right-hand side from the products of the state with the matrices (md = M d,
  /// mv = M v, ..., kd = K d): r = M hM + C hC + K hK, entry by entry.
  void historyLoad(const Eigen::VectorXd& md, const Eigen::VectorXd& mv, const Eigen::VectorXd& ma,
                   const Eigen::VectorXd& cd, const Eigen::VectorXd& cv, const Eigen::VectorXd& ca,
                   const Eigen::VectorXd& kd, Eigen::VectorXd& r) const {
    const double c_cd = (1.0 + alpha_) * a1_, c_cv = alpha_ - (1.0 + alpha_) * a4_,
                 c_ca = -(1.0 + alpha_) * a5_;
    r.noalias() = a0_ * md + a2_ * mv + a3_ * ma + c_cd * cd + c_cv * cv + c_ca * ca + alpha_ * kd;
  }

  /// Newmark updates: given d_{n+1} and the state at n, overwrite v and a with v_{n+1}, a_{n+1}.
  template <class V>
  void update(const V& d_new, const V& d_old, Eigen::Ref<Eigen::VectorXd> v,
              Eigen::Ref<Eigen::VectorXd> a) const {
    // Coefficient by coefficient, so a step allocates no temporary.
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      const double a_new = a0_ * (d_new[i] - d_old[i]) - a2_ * v[i] - a3_ * a[i];
      v[i] = v[i] + dt_ * ((1.0 - gamma_) * a[i] + gamma_ * a_new);
      a[i] = a_new;
    }
  }

 private:
  TimeIntegrator(double dt, double alpha, double beta, double gamma);
  double dt_, alpha_, beta_, gamma_;
  double a0_, a1_, a2_, a3_, a4_, a5_;
};

}  // namespace vbi
