#include "vbi_monitor/core/vbi/refactoring_bridge_solver.h"

namespace vbi {

RefactoringBridgeSolver::RefactoringBridgeSolver(const SparseMatrix& k)
    : n_(static_cast<int>(k.rows())) {
  factor_.compute(k);
  for (int c = 0; c < k.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(k, c); it; ++it)
      k_triplets_.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
}

Eigen::VectorXd RefactoringBridgeSolver::solve(const Eigen::VectorXd& b,
                                               const std::vector<InterpolationRow>& rows,
                                               const Eigen::MatrixXd& s,
                                               const Eigen::VectorXd& h) {
  const int nw = static_cast<int>(rows.size());
  std::vector<Eigen::Triplet<double>> t = k_triplets_;
  Eigen::VectorXd rhs = b;
  // Triplets in the order (wheel i, its DOF p, wheel j, its DOF q): the sums of duplicates, and
  // so the factor's bits, depend on it.
  for (int i = 0; i < nw; ++i) {
    rows[i].scatterAdd(h[i], rhs);
    for (int p = 0; p < 4; ++p) {
      const int di = rows[i].dof[p];
      if (di < 0) continue;
      for (int j = 0; j < nw; ++j) {
        if (s(i, j) == 0.0) continue;
        for (int q = 0; q < 4; ++q) {
          const int dj = rows[j].dof[q];
          if (dj >= 0) t.emplace_back(di, dj, rows[i].weight[p] * s(i, j) * rows[j].weight[q]);
        }
      }
    }
  }
  SparseMatrix a(n_, n_);
  a.setFromTriplets(t.begin(), t.end());
  SparseCholesky f;
  f.compute(a);
  return f.solve(rhs);
}

}  // namespace vbi
