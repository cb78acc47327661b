#include "vbi_monitor/core/vbi/woodbury_bridge_solver.h"

#include <iterator>

namespace vbi {

WoodburyBridgeSolver::WoodburyBridgeSolver(const SparseMatrix& k) : n_(static_cast<int>(k.rows())) {
  factor_.compute(k);
}

const Eigen::VectorXd& WoodburyBridgeSolver::column(int dof) {
  auto it = columns_.find(dof);
  if (it == columns_.end()) {
    // Wheels move towards +x and a line's DOFs are numbered along it: a wheel that needs the
    // column of `dof` will soon need those after it. Solving several right-hand sides at once
    // costs a fraction per column of solving them one by one (BLAS-3 in the supernodal solve).
    std::vector<int> block;
    for (int d = dof; d < n_ && static_cast<int>(block.size()) < kPrefetchColumns; ++d) {
      if (!columns_.count(d)) block.push_back(d);
    }
    Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n_, static_cast<Eigen::Index>(block.size()));
    for (size_t c = 0; c < block.size(); ++c) e(block[c], static_cast<Eigen::Index>(c)) = 1.0;
    const Eigen::MatrixXd cols = factor_.solve(e);
    for (size_t c = 0; c < block.size(); ++c) {
      // Prefetched columns are kept until used (or for kPrefetchGrace steps).
      columns_.emplace(block[c], Column{cols.col(static_cast<Eigen::Index>(c)),
                                        step_ + (c == 0 ? 0 : kPrefetchGrace)});
    }
    column_solves_ += static_cast<long>(block.size());
    ++block_solves_;
    it = columns_.find(dof);
  }
  it->second.last_used = step_;  // used now (a prefetched column starts ageing)
  return it->second.values;
}

void WoodburyBridgeSolver::evictOldColumns() {
  // Wheels move forward a node at a time: drop columns no wheel has used for a few steps.
  if (columns_.size() < 64) return;
  for (auto it = columns_.begin(); it != columns_.end();) {
    it = (step_ - it->second.last_used > 4) ? columns_.erase(it) : std::next(it);
  }
}

Eigen::VectorXd WoodburyBridgeSolver::solve(const Eigen::VectorXd& b,
                                            const std::vector<InterpolationRow>& rows,
                                            const Eigen::MatrixXd& s, const Eigen::VectorXd& h) {
  ++step_;
  const int nw = static_cast<int>(rows.size());
  // z_j = K^-1 N_j^T = sum_p w_jp col(d_jp) from cached columns (never formed as an
  // n x n_wheels matrix).
  Eigen::VectorXd y = factor_.solve(b);
  if (nw == 0) return y;
  struct Term {
    const Eigen::VectorXd* col;
    double w;
    int wheel;
  };
  std::vector<Term> terms;
  terms.reserve(4 * nw);
  for (int j = 0; j < nw; ++j)
    for (int p = 0; p < 4; ++p)
      if (rows[j].dof[p] >= 0) terms.push_back({&column(rows[j].dof[p]), rows[j].weight[p], j});
  evictOldColumns();
  for (const Term& t : terms) y += (t.w * h[t.wheel]) * *t.col;  // y = K^-1 (b + N^T h)
  Eigen::MatrixXd nz = Eigen::MatrixXd::Zero(nw, nw);  // N K^-1 N^T
  Eigen::VectorXd ny(nw);                              // N y
  for (int i = 0; i < nw; ++i) {
    ny[i] = rows[i].dot(y);
    for (int p = 0; p < 4; ++p) {
      const int d = rows[i].dof[p];
      if (d < 0) continue;
      for (const Term& t : terms) nz(i, t.wheel) += rows[i].weight[p] * t.w * (*t.col)[d];
    }
  }
  const Eigen::MatrixXd small = Eigen::MatrixXd::Identity(nw, nw) + s * nz;
  const Eigen::VectorXd c = small.partialPivLu().solve(s * ny);
  for (const Term& t : terms) y -= (t.w * c[t.wheel]) * *t.col;
  return y;
}

}  // namespace vbi
