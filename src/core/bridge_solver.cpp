#include "vbi_monitor/core/bridge_solver.h"

#include <algorithm>

namespace vbi {

BridgeSolver::BridgeSolver(const SparseMatrix& k, CouplingSolver mode) : k_(k), mode_(mode) {
  factor_.compute(k_);
  if (mode_ == CouplingSolver::kRefactorEveryStep) {
    for (int c = 0; c < k_.outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(k_, c); it; ++it)
        k_triplets_.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()),
                                 it.value());
  }
}

const Eigen::VectorXd& BridgeSolver::column(int dof) {
  auto it = columns_.find(dof);
  if (it == columns_.end()) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(k_.rows());
    e[dof] = 1.0;
    it = columns_.emplace(dof, Column{factor_.solve(e), step_}).first;
    ++column_solves_;
  }
  it->second.last_used = step_;
  return it->second.values;
}

void BridgeSolver::evictOldColumns() {
  // Wheels move forward a node at a time: drop columns no wheel has used for a few steps.
  if (columns_.size() < 64) return;
  for (auto it = columns_.begin(); it != columns_.end();) {
    it = (step_ - it->second.last_used > 4) ? columns_.erase(it) : std::next(it);
  }
}

Eigen::VectorXd BridgeSolver::solve(const Eigen::VectorXd& b,
                                    const std::vector<InterpolationRow>& rows,
                                    const Eigen::MatrixXd& s, const Eigen::VectorXd& h) {
  ++step_;
  const int nw = static_cast<int>(rows.size());
  const int n = static_cast<int>(b.size());
  if (mode_ == CouplingSolver::kRefactorEveryStep) {
    std::vector<Eigen::Triplet<double>> t = k_triplets_;
    Eigen::VectorXd rhs = b;
    for (int i = 0; i < nw; ++i) {
      for (int p = 0; p < 4; ++p) {
        const int di = rows[i].dof[p];
        if (di < 0) continue;
        rhs[di] += rows[i].weight[p] * h[i];
        for (int j = 0; j < nw; ++j) {
          if (s(i, j) == 0.0) continue;
          for (int q = 0; q < 4; ++q) {
            const int dj = rows[j].dof[q];
            if (dj >= 0) t.emplace_back(di, dj, rows[i].weight[p] * s(i, j) * rows[j].weight[q]);
          }
        }
      }
    }
    SparseMatrix a(n, n);
    a.setFromTriplets(t.begin(), t.end());
    SparseCholesky f;
    f.compute(a);
    return f.solve(rhs);
  }

  // Factor once + Woodbury. Z = K^-1 N^T from cached columns.
  Eigen::MatrixXd z = Eigen::MatrixXd::Zero(n, nw);
  for (int j = 0; j < nw; ++j)
    for (int p = 0; p < 4; ++p)
      if (rows[j].dof[p] >= 0) z.col(j) += rows[j].weight[p] * column(rows[j].dof[p]);
  evictOldColumns();
  Eigen::VectorXd y = factor_.solve(b);
  if (nw == 0) return y;
  y += z * h;
  Eigen::MatrixXd nz(nw, nw);  // N Z = N K^-1 N^T
  Eigen::VectorXd ny(nw);
  for (int i = 0; i < nw; ++i) {
    Eigen::VectorXd zi_row = Eigen::VectorXd::Zero(nw);
    double nyi = 0.0;
    for (int p = 0; p < 4; ++p) {
      const int d = rows[i].dof[p];
      if (d < 0) continue;
      zi_row += rows[i].weight[p] * z.row(d).transpose();
      nyi += rows[i].weight[p] * y[d];
    }
    nz.row(i) = zi_row.transpose();
    ny[i] = nyi;
  }
  const Eigen::MatrixXd small = Eigen::MatrixXd::Identity(nw, nw) + s * nz;
  const Eigen::VectorXd c = small.partialPivLu().solve(s * ny);
  return y - z * c;
}

}  // namespace vbi
