// Sparse LU factorisation of a square non-symmetric matrix with UMFPACK, for the refactor
// baseline of the non-symmetric coupled step (the consistent contact kinematics).
#pragma once

#include <Eigen/Sparse>
#include <memory>

namespace vbi {

/// Owns one UMFPACK factor (Eigen's UmfPackSupport) behind a pimpl, so callers need no
/// SuiteSparse header. The symbolic analysis (column ordering, pattern) is kept between
/// numeric factorisations of matrices of the same pattern, as a finite-element package does.
class SparseLu {
 public:
  SparseLu();
  ~SparseLu();
  SparseLu(SparseLu&&) noexcept;
  SparseLu& operator=(SparseLu&&) noexcept;

  /// Symbolic analysis of A's pattern (its values do not matter), for refactor().
  void analyzePattern(const Eigen::SparseMatrix<double>& a);
  /// Numeric factorisation on the kept analysis; A's pattern must be the one analysed. Throws
  /// std::runtime_error if A is singular.
  void refactor(const Eigen::SparseMatrix<double>& a);
  /// x = A^-1 b (x and b may not alias).
  void solveInto(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vbi
