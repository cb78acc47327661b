#include "vbi_monitor/core/vbi/woodbury_bridge_solver.h"

#include <algorithm>

namespace vbi {

WoodburyBridgeSolver::WoodburyBridgeSolver(const SparseMatrix& k, std::size_t cache_budget_bytes)
    : n_(static_cast<int>(k.rows())),
      cache_budget_bytes_(cache_budget_bytes),
      factor_(SparseCholesky::Kind::kSimplicial),
      slot_of_dof_(static_cast<size_t>(k.rows()), -1) {
  factor_.compute(k);
  block_rhs_ = Eigen::MatrixXd::Zero(n_, kPrefetchColumns);
}

WoodburyBridgeSolver::WoodburyBridgeSolver(const SparseCholesky& factor,
                                           std::size_t cache_budget_bytes)
    : n_(factor.rows()),
      cache_budget_bytes_(cache_budget_bytes),
      factor_(factor),
      slot_of_dof_(static_cast<size_t>(factor.rows()), -1) {
  block_rhs_ = Eigen::MatrixXd::Zero(n_, kPrefetchColumns);
}

std::size_t WoodburyBridgeSolver::cacheBytes() const { return blocks_.size() * blockBytes(); }

void WoodburyBridgeSolver::addBlock() {
  const int block = static_cast<int>(blocks_.size());
  // Not zeroed: a block is written whole by its solve before it is read, and memory reserved for
  // a long train becomes resident only as the train reaches it.
  blocks_.emplace_back(new double[static_cast<std::size_t>(n_) * kPrefetchColumns]);
  block_live_.push_back(0);
  const int slots = (block + 1) * kPrefetchColumns;
  slot_dof_.resize(slots, -1);
  slot_last_used_.resize(slots, 0);
  free_blocks_.reserve(blocks_.size());  // releasing a block then never allocates
  free_blocks_.push_back(block);
}

void WoodburyBridgeSolver::reserveColumns(int columns) {
  while (static_cast<long>(blocks_.size()) * kPrefetchColumns < columns &&
         cacheBytes() + blockBytes() <= cache_budget_bytes_) {
    addBlock();
  }
}

void WoodburyBridgeSolver::releaseSlot(int slot) {
  slot_of_dof_[slot_dof_[slot]] = -1;
  slot_dof_[slot] = -1;
  --cached_;
  const int block = slot / kPrefetchColumns;
  if (--block_live_[block] == 0) free_blocks_.push_back(block);
}

int WoodburyBridgeSolver::freeBlock() {
  const int slots = static_cast<int>(slot_dof_.size());
  if (free_blocks_.empty()) {
    // Trains run towards +x and the rail's DOFs are numbered along it: a column behind every
    // wheel is not needed again by this train. The others are kept for the wheels that follow,
    // so each column is solved once per train, not once per wheel.
    for (int slot = 0; slot < slots; ++slot) {
      if (slot_dof_[slot] >= 0 && slot_dof_[slot] < rear_dof_) releaseSlot(slot);
    }
  }
  if (free_blocks_.empty() && cacheBytes() + blockBytes() > cache_budget_bytes_) {
    // Over the memory budget (a long train on a long bridge): free the columns no wheel has
    // used for a few steps, to be solved again when the next wheel comes.
    for (int slot = 0; slot < slots; ++slot) {
      if (slot_dof_[slot] >= 0 && step_ - slot_last_used_[slot] > kKeepSteps) releaseSlot(slot);
    }
  }
  if (free_blocks_.empty()) addBlock();
  const int block = free_blocks_.back();
  free_blocks_.pop_back();
  return block;
}

int WoodburyBridgeSolver::column(int dof) {
  int slot = slot_of_dof_[dof];
  if (slot < 0) {
    // Wheels move towards +x and a line's DOFs are numbered along it: a wheel that needs the
    // column of `dof` will soon need those after it. Solving several right-hand sides at once
    // costs a fraction per column of solving them one by one (each entry of the factor is read
    // once for all). Always kPrefetchColumns right-hand sides (zero ones past the last DOF), so
    // the solve's work space keeps its size; they are written straight into a block.
    int cols[kPrefetchColumns];
    int nb = 0;
    for (int d = dof; d < n_ && nb < kPrefetchColumns; ++d) {
      if (slot_of_dof_[d] < 0) cols[nb++] = d;
    }
    const int block = freeBlock();
    for (int c = 0; c < nb; ++c) block_rhs_(cols[c], c) = 1.0;
    factor_.solveInterleavedInto(block_rhs_, blocks_[block].get());
    for (int c = 0; c < nb; ++c) {
      block_rhs_(cols[c], c) = 0.0;
      const int s = block * kPrefetchColumns + c;
      slot_dof_[s] = cols[c];
      slot_of_dof_[cols[c]] = s;
      // Prefetched columns are kept until used (or for kPrefetchGrace steps).
      slot_last_used_[s] = step_ + (c == 0 ? 0 : kPrefetchGrace);
      ++cached_;
    }
    block_live_[block] = nb;
    if (nb == 0) free_blocks_.push_back(block);  // (cannot happen: dof itself is uncached)
    column_solves_ += nb;
    ++block_solves_;
    slot = slot_of_dof_[dof];
  }
  slot_last_used_[slot] = step_;  // used now (a prefetched column starts ageing)
  return slot;
}

void WoodburyBridgeSolver::solveWith(const Eigen::VectorXd& b,
                                     const std::vector<InterpolationRow>& rows,
                                     const Eigen::MatrixXd& s,
                                     const std::vector<InterpolationRow>* v_rows,
                                     const Eigen::VectorXd& h, Eigen::VectorXd& d) {
  ++step_;
  const int nw = static_cast<int>(rows.size());
  rhs_ = b;
  for (int j = 0; j < nw; ++j) rows[j].scatterAdd(h[j], rhs_);  // b + N^T h
  // Only the wheels with contact stiffness enter the correction: a moving force (a zero row and
  // column of S) has c = 0 exactly, so it needs no columns (an HSLM train of forces: none). In
  // the general form (V given, S n_wheels x m) every wheel takes part.
  active_.clear();
  for (int j = 0; j < nw; ++j) {
    if (v_rows || s.row(j).cwiseAbs().maxCoeff() > 0.0 || s.col(j).cwiseAbs().maxCoeff() > 0.0) {
      active_.push_back(j);
    }
  }
  const int na = static_cast<int>(active_.size());
  terms_.clear();
  for (int a = 0; a < na; ++a) {
    const InterpolationRow& row = rows[active_[a]];
    for (int p = 0; p < InterpolationRow::kMaxTerms; ++p)
      if (row.dof[p] >= 0) terms_.push_back({-1, row.dof[p], row.weight[p], a});
  }
  if (terms_.empty()) {
    factor_.solveInto(rhs_, d);
    return;
  }
  rear_dof_ = n_;
  for (const Term& t : terms_) rear_dof_ = std::min(rear_dof_, t.dof);
  // S of the active wheels (S itself when all are: the common case, no copy).
  const bool all_active = na == nw;
  if (!all_active) {
    s_active_.resize(na, na);
    for (int a = 0; a < na; ++a)
      for (int c = 0; c < na; ++c) s_active_(a, c) = s(active_[a], active_[c]);
  }
  const Eigen::MatrixXd& sa = all_active ? s : s_active_;
  // Slots after every miss is solved: a miss may grow the cache, never move a cached column.
  for (Term& t : terms_) t.slot = column(t.dof);
  const std::vector<InterpolationRow>& vr = v_rows ? *v_rows : rows;
  const int nv = v_rows ? static_cast<int>(vr.size()) : na;
  if (v_rows) {
    // V Z (m x n_wheels), read from the same columns at V's DOFs (those of the wheels'
    // elements).
    v_terms_.clear();
    for (int k = 0; k < nv; ++k)
      for (int p = 0; p < InterpolationRow::kMaxTerms; ++p)
        if (vr[k].dof[p] >= 0) v_terms_.push_back({-1, vr[k].dof[p], vr[k].weight[p], k});
    nz_.setZero(nv, na);
    for (const Term& ti : v_terms_) {
      for (const Term& tj : terms_) {
        nz_(ti.wheel, tj.wheel) += ti.w * tj.w * value(tj.slot, ti.dof);
      }
    }
  } else {
    // N Z = N K^-1 N^T from the columns at the DOFs under the wheels, wheel pair by wheel pair
    // (a wheel's terms are consecutive), so the few columns of one pair are read together; each
    // entry's sum is taken in the order of a plain loop over the terms.
    nz_.resize(na, na);
    term_begin_.assign(static_cast<size_t>(na) + 1, static_cast<int>(terms_.size()));
    for (int q = static_cast<int>(terms_.size()) - 1; q >= 0; --q) term_begin_[terms_[q].wheel] = q;
    for (int a = na - 1; a >= 0; --a) term_begin_[a] = std::min(term_begin_[a], term_begin_[a + 1]);
    for (int a = 0; a < na; ++a) {
      for (int b2 = 0; b2 < na; ++b2) {
        double acc = 0.0;
        for (int qi = term_begin_[a]; qi < term_begin_[a + 1]; ++qi) {
          const Term& ti = terms_[qi];
          for (int qj = term_begin_[b2]; qj < term_begin_[b2 + 1]; ++qj) {
            const Term& tj = terms_[qj];
            acc += ti.w * tj.w * value(tj.slot, ti.dof);
          }
        }
        nz_(a, b2) = acc;
      }
    }
  }
  // y = K^-1 (b + N^T h); c = (I + S V Z)^-1 S V y; d = K^-1 (b + N^T (h - c)).
  factor_.solveInto(rhs_, y_);
  ny_.resize(nv);
  if (v_rows) {
    for (int k = 0; k < nv; ++k) ny_[k] = vr[k].dot(y_);
  } else {
    for (int a = 0; a < na; ++a) ny_[a] = rows[active_[a]].dot(y_);
  }
  small_.resize(na, na);
  small_.noalias() = sa * nz_;
  small_.diagonal().array() += 1.0;
  sny_.resize(na);
  sny_.noalias() = sa * ny_;
  lu_.compute(small_);
  c_.resize(na);
  c_ = lu_.solve(sny_);
  for (int a = 0; a < na; ++a) rows[active_[a]].scatterAdd(-c_[a], rhs_);
  factor_.solveInto(rhs_, d);
}

}  // namespace vbi
