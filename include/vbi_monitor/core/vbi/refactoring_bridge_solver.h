// The baseline coupling solver: Khat_b + N^T S N assembled and factored at every step.
#pragma once

#include "vbi_monitor/core/fem/sparse_cholesky.h"
#include "vbi_monitor/core/vbi/bridge_solver.h"

namespace vbi {

class RefactoringBridgeSolver : public BridgeSolver {
 public:
  /// Keeps the effective matrix's entries and factors it for solveBase() (throws
  /// std::runtime_error if it is not SPD).
  explicit RefactoringBridgeSolver(const SparseMatrix& effective_matrix);

  Eigen::VectorXd solve(const Eigen::VectorXd& b, const std::vector<InterpolationRow>& rows,
                        const Eigen::MatrixXd& s, const Eigen::VectorXd& h) override;
  Eigen::VectorXd solveBase(const Eigen::VectorXd& b) const override { return factor_.solve(b); }
  CouplingSolver mode() const override { return CouplingSolver::kRefactorEveryStep; }

 private:
  int n_;
  SparseCholesky factor_;
  std::vector<Eigen::Triplet<double>> k_triplets_;
};

}  // namespace vbi
