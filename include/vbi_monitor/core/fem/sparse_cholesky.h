// Sparse Cholesky factorisation of a symmetric positive definite matrix with CHOLMOD.
#pragma once

#include <Eigen/Sparse>
#include <memory>
#include <vector>

namespace vbi {

/// Owns one CHOLMOD factor (Eigen's CholmodSupport). The bridge's effective matrix is factored
/// once per time step size; each solve is one forward and one backward triangular solve.
/// Solves reuse workspace kept in the object: one object must not be used by two threads at once.
class SparseCholesky {
 public:
  enum class Kind {
    kAuto,        ///< CHOLMOD chooses simplicial LDL^T or supernodal LL^T from the fill
    kSimplicial,  ///< simplicial LDL^T always, solved here: no allocation per solve (CHOLMOD 3's
                  ///< simplicial solve reallocates work space at every call)
    /// kSimplicial on a nested-dissection ordering (METIS; CHOLMOD's default ordering if METIS
    /// is missing): more fill than the minimum-degree ordering, but a short elimination tree, so
    /// a right-hand side with a few nonzeros stays sparse through the forward solve (the
    /// factor-once coupling solver's columns, forwardUnit()).
    kSimplicialNestedDissection,
  };
  explicit SparseCholesky(Kind kind = Kind::kAuto);
  ~SparseCholesky();
  /// A copy of other's factor with its own work space (cholmod_copy_factor: a copy of L, no
  /// analysis or factorisation), so that threads can solve with the same matrix at once, each
  /// with its copy.
  SparseCholesky(const SparseCholesky& other);
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;

  /// Symbolic analysis + numeric factorisation. Throws std::runtime_error if A is not SPD.
  void compute(const Eigen::SparseMatrix<double>& a);
  /// Symbolic analysis (fill-reducing ordering, elimination tree, pattern of the factor) of the
  /// pattern of A (its values do not matter), for refactor().
  void analyzePattern(const Eigen::SparseMatrix<double>& a);
  /// Numeric factorisation on the kept symbolic analysis. A's pattern must be the one analysed
  /// (entries outside it would be dropped). Throws std::runtime_error if A is not SPD.
  void refactor(const Eigen::SparseMatrix<double>& a);
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /// x = A^-1 b without a heap allocation once x has the size of b and a first solve has been
  /// made (CHOLMOD's workspace is kept). x and b may not alias.
  void solveInto(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;
  /// X = A^-1 B, without a heap allocation once X has B's shape and a solve of that many
  /// columns has been made.
  void solveInto(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const;
  /// X = A^-1 B written row by row into x (rows x cols doubles): x[i * cols + j] = X(i, j), the
  /// solutions of one row side by side. Without a heap allocation for 8 right-hand sides on a
  /// simplicial factor (the column blocks of the factor-once solver); the same values as
  /// solveInto.
  void solveInterleavedInto(const Eigen::MatrixXd& b, double* x) const;
  int rows() const { return rows_; }

  // The two halves of a solve, for solvers that work between them (a simplicial factor only;
  // std::logic_error otherwise). With P A P^T = L D L^T (L unit lower triangular):
  // A^-1 = P^T L^-T D^-1 L^-1 P.
  /// z = L^-1 P b (elimination order), without a heap allocation once z has b's size.
  void forwardInto(const Eigen::VectorXd& b, Eigen::VectorXd& z) const;
  /// x = P^T L^-T D^-1 z; z is overwritten. Without a heap allocation once x has z's size.
  void backwardInto(Eigen::VectorXd& z, Eigen::VectorXd& x) const;
  /// Position of `dof` in the elimination order.
  int pivotOf(int dof) const;
  /// Elimination-tree parent of pivot k (-1 for a root). The nonzeros of L^-1 e_k lie on the
  /// path from k to its root, in ascending order.
  const std::vector<int>& eliminationParent() const;
  /// Number of pivots on the path from pivot k to its root (k included).
  int pathLength(int k) const;
  /// D of pivot k.
  double pivot(int k) const;
  /// L^-1 e_k along the path from pivot k to its root: values[t] is the entry at the t-th pivot
  /// of the path (values[0] = 1). `work` is n zeros and is left so. Returns the path length.
  int forwardUnit(int k, double* values, double* work) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int rows_ = 0;
  Kind kind_ = Kind::kAuto;
};

}  // namespace vbi
