#include "vbi_monitor/core/vbi/refactoring_bridge_solver.h"

#include <algorithm>

namespace vbi {

RefactoringBridgeSolver::RefactoringBridgeSolver(const SparseMatrix& k)
    : n_(static_cast<int>(k.rows())), k_(k) {
  k_.makeCompressed();
  factor_.compute(k_);
}

long RefactoringBridgeSolver::find(int row, int col) const {
  const int* begin = coupled_.innerIndexPtr() + coupled_.outerIndexPtr()[col];
  const int* end = coupled_.innerIndexPtr() + coupled_.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  return (it != end && *it == row) ? static_cast<long>(it - coupled_.innerIndexPtr()) : -1;
}

void RefactoringBridgeSolver::analyze(const std::vector<InterpolationRow>& rows,
                                      const Eigen::MatrixXd& s) {
  const int nw = static_cast<int>(rows.size());
  std::vector<std::vector<int>> window(nw);
  for (int i = 0; i < nw; ++i) {
    for (int p = 0; p < 4; ++p) {
      const int d = rows[i].dof[p];
      for (int a = d; d >= 0 && a <= std::min(n_ - 1, d + kLookaheadDofs); ++a) {
        window[i].push_back(a);
      }
    }
  }
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(k_.nonZeros()));
  for (int c = 0; c < k_.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(k_, c); it; ++it)
      t.emplace_back(static_cast<int>(it.row()), c, 0.0);
  for (int i = 0; i < nw; ++i)
    for (int j = 0; j < nw; ++j)
      if (s(i, j) != 0.0 || s(j, i) != 0.0)
        for (int a : window[i])
          for (int b : window[j]) t.emplace_back(a, b, 0.0);
  coupled_ = SparseMatrix(n_, n_);
  coupled_.setFromTriplets(t.begin(), t.end());  // explicit zeros: the pattern
  coupled_.makeCompressed();
  k_pos_.clear();
  for (int c = 0; c < k_.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(k_, c); it; ++it)
      k_pos_.push_back(find(static_cast<int>(it.row()), c));
  coupled_factor_.analyzePattern(coupled_);
  ++analyses_;
}

void RefactoringBridgeSolver::solveInto(const Eigen::VectorXd& b,
                                        const std::vector<InterpolationRow>& rows,
                                        const Eigen::MatrixXd& s, const Eigen::VectorXd& h,
                                        Eigen::VectorXd& d) {
  const int nw = static_cast<int>(rows.size());
  // Positions of the contact entries (wheel i, its DOF p, wheel j, its DOF q) in the analysed
  // pattern; a new analysis if one is outside it.
  for (int attempt = 0; attempt < 2; ++attempt) {
    contact_pos_.clear();
    bool covered = analyses_ > 0;
    for (int i = 0; i < nw && covered; ++i)
      for (int p = 0; p < 4 && covered; ++p) {
        const int di = rows[i].dof[p];
        if (di < 0) continue;
        for (int j = 0; j < nw && covered; ++j) {
          if (s(i, j) == 0.0) continue;
          for (int q = 0; q < 4 && covered; ++q) {
            const int dj = rows[j].dof[q];
            if (dj < 0) continue;
            const long pos = find(di, dj);
            covered = pos >= 0;
            contact_pos_.push_back(pos);
          }
        }
      }
    if (covered) break;
    analyze(rows, s);
  }
  // Numeric assembly on the kept pattern, then numeric factorisation only.
  double* values = coupled_.valuePtr();
  std::fill(values, values + coupled_.nonZeros(), 0.0);
  const double* kv = k_.valuePtr();
  for (size_t e = 0; e < k_pos_.size(); ++e) values[k_pos_[e]] = kv[e];
  rhs_ = b;
  size_t e = 0;
  for (int i = 0; i < nw; ++i) {
    rows[i].scatterAdd(h[i], rhs_);
    for (int p = 0; p < 4; ++p) {
      if (rows[i].dof[p] < 0) continue;
      for (int j = 0; j < nw; ++j) {
        if (s(i, j) == 0.0) continue;
        for (int q = 0; q < 4; ++q) {
          if (rows[j].dof[q] < 0) continue;
          values[contact_pos_[e++]] += rows[i].weight[p] * s(i, j) * rows[j].weight[q];
        }
      }
    }
  }
  coupled_factor_.refactor(coupled_);
  coupled_factor_.solveInto(rhs_, d);
}

}  // namespace vbi
