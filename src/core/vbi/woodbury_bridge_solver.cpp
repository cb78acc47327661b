#include "vbi_monitor/core/vbi/woodbury_bridge_solver.h"

#include <algorithm>

namespace vbi {

WoodburyBridgeSolver::WoodburyBridgeSolver(const SparseMatrix& k)
    : n_(static_cast<int>(k.rows())),
      factor_(SparseCholesky::Kind::kSimplicial),
      slot_of_dof_(static_cast<size_t>(k.rows()), -1) {
  factor_.compute(k);
  block_rhs_ = Eigen::MatrixXd::Zero(n_, kPrefetchColumns);
}

WoodburyBridgeSolver::WoodburyBridgeSolver(const SparseCholesky& factor)
    : n_(factor.rows()), factor_(factor), slot_of_dof_(static_cast<size_t>(factor.rows()), -1) {
  block_rhs_ = Eigen::MatrixXd::Zero(n_, kPrefetchColumns);
}

int WoodburyBridgeSolver::freeSlot() {
  if (free_slots_.empty()) {
    // Wheels move forward a node at a time: free the columns no wheel has used for a few steps.
    for (int slot = 0; slot < static_cast<int>(slot_dof_.size()); ++slot) {
      if (slot_dof_[slot] >= 0 && step_ - slot_last_used_[slot] > kKeepSteps) {
        slot_of_dof_[slot_dof_[slot]] = -1;
        slot_dof_[slot] = -1;
        free_slots_.push_back(slot);
        --cached_;
      }
    }
  }
  if (free_slots_.empty()) {
    // Grow the pool (its size settles after the first steps with every wheel on the bridge).
    const int old = static_cast<int>(pool_.cols());
    const int grown = std::max(2 * old, 4 * kPrefetchColumns);
    pool_.conservativeResize(n_, grown);
    slot_dof_.resize(grown, -1);
    slot_last_used_.resize(grown, 0);
    for (int slot = grown - 1; slot >= old; --slot) free_slots_.push_back(slot);
  }
  const int slot = free_slots_.back();
  free_slots_.pop_back();
  return slot;
}

int WoodburyBridgeSolver::column(int dof) {
  int slot = slot_of_dof_[dof];
  if (slot < 0) {
    // Wheels move towards +x and a line's DOFs are numbered along it: a wheel that needs the
    // column of `dof` will soon need those after it. Solving several right-hand sides at once
    // costs a fraction per column of solving them one by one (BLAS-3 in the supernodal solve).
    // Always kPrefetchColumns right-hand sides (zero ones past the last DOF), so the solve's
    // work space keeps its size.
    int block[kPrefetchColumns];
    int nb = 0;
    for (int d = dof; d < n_ && nb < kPrefetchColumns; ++d) {
      if (slot_of_dof_[d] < 0) block[nb++] = d;
    }
    for (int c = 0; c < nb; ++c) block_rhs_(block[c], c) = 1.0;
    factor_.solveInto(block_rhs_, block_cols_);
    for (int c = 0; c < nb; ++c) {
      block_rhs_(block[c], c) = 0.0;
      const int s = freeSlot();
      pool_.col(s) = block_cols_.col(c);
      slot_dof_[s] = block[c];
      slot_of_dof_[block[c]] = s;
      // Prefetched columns are kept until used (or for kPrefetchGrace steps).
      slot_last_used_[s] = step_ + (c == 0 ? 0 : kPrefetchGrace);
      ++cached_;
    }
    column_solves_ += nb;
    ++block_solves_;
    slot = slot_of_dof_[dof];
  }
  slot_last_used_[slot] = step_;  // used now (a prefetched column starts ageing)
  return slot;
}

void WoodburyBridgeSolver::solveInto(const Eigen::VectorXd& b,
                                     const std::vector<InterpolationRow>& rows,
                                     const Eigen::MatrixXd& s, const Eigen::VectorXd& h,
                                     Eigen::VectorXd& d) {
  ++step_;
  const int nw = static_cast<int>(rows.size());
  rhs_ = b;
  for (int j = 0; j < nw; ++j) rows[j].scatterAdd(h[j], rhs_);  // b + N^T h
  terms_.clear();
  for (int j = 0; j < nw; ++j)
    for (int p = 0; p < 4; ++p)
      if (rows[j].dof[p] >= 0) terms_.push_back({-1, rows[j].dof[p], rows[j].weight[p], j});
  if (terms_.empty()) {
    factor_.solveInto(rhs_, d);
    return;
  }
  // Slots after every miss is solved: a miss may grow the pool, never move a cached column.
  for (Term& t : terms_) t.slot = column(t.dof);
  // N Z = N K^-1 N^T from the columns at the DOFs under the wheels (n_wheels x n_wheels).
  nz_.setZero(nw, nw);
  for (const Term& ti : terms_) {
    for (const Term& tj : terms_) nz_(ti.wheel, tj.wheel) += ti.w * tj.w * pool_(ti.dof, tj.slot);
  }
  // y = K^-1 (b + N^T h); c = (I + S N Z)^-1 S N y; d = K^-1 (b + N^T (h - c)).
  factor_.solveInto(rhs_, y_);
  ny_.resize(nw);
  for (int i = 0; i < nw; ++i) ny_[i] = rows[i].dot(y_);
  small_.resize(nw, nw);
  small_.noalias() = s * nz_;
  small_.diagonal().array() += 1.0;
  sny_.resize(nw);
  sny_.noalias() = s * ny_;
  lu_.compute(small_);
  c_.resize(nw);
  c_ = lu_.solve(sny_);
  for (int j = 0; j < nw; ++j) rows[j].scatterAdd(-c_[j], rhs_);
  factor_.solveInto(rhs_, d);
}

}  // namespace vbi
