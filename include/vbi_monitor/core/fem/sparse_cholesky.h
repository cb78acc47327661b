// Sparse Cholesky factorisation of a symmetric positive definite matrix with CHOLMOD.
#pragma once

#include <Eigen/Sparse>
#include <memory>

namespace vbi {

/// Owns one CHOLMOD factor (Eigen's CholmodSupport). The bridge's effective matrix is factored
/// once per time step size; each solve is one forward and one backward triangular solve.
class SparseCholesky {
 public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;

  /// Symbolic analysis + numeric factorisation. Throws std::runtime_error if A is not SPD.
  void compute(const Eigen::SparseMatrix<double>& a);
  /// Numeric refactorisation with the pattern of the last compute() (same sparsity).
  void refactor(const Eigen::SparseMatrix<double>& a);
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;
  int rows() const { return rows_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int rows_ = 0;
};

}  // namespace vbi
