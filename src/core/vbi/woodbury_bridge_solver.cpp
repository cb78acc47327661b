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

std::size_t WoodburyBridgeSolver::cacheBytes() const {
  return chunks_.size() * sizeof(double) * static_cast<std::size_t>(n_) * kChunkColumns;
}

void WoodburyBridgeSolver::addChunk() {
  const int slots = static_cast<int>(slot_dof_.size());
  chunks_.emplace_back(n_, kChunkColumns);
  const int grown = slots + kChunkColumns;
  slot_dof_.resize(grown, -1);
  slot_last_used_.resize(grown, 0);
  // Free slots are taken from the back: the new chunk's first slot first.
  std::vector<int> fresh;
  for (int slot = grown - 1; slot >= slots; --slot) fresh.push_back(slot);
  free_slots_.reserve(static_cast<size_t>(grown));  // releasing a slot then never allocates
  free_slots_.insert(free_slots_.begin(), fresh.begin(), fresh.end());
}

void WoodburyBridgeSolver::reserveColumns(int columns) {
  while (static_cast<long>(chunks_.size()) * kChunkColumns < columns &&
         cacheBytes() + chunkBytes() <= cache_budget_bytes_) {
    addChunk();
  }
}

int WoodburyBridgeSolver::freeSlot() {
  const int slots = static_cast<int>(slot_dof_.size());
  auto release = [&](int slot) {
    slot_of_dof_[slot_dof_[slot]] = -1;
    slot_dof_[slot] = -1;
    free_slots_.push_back(slot);
    --cached_;
  };
  if (free_slots_.empty()) {
    // Trains run towards +x and the rail's DOFs are numbered along it: a column behind every
    // wheel is not needed again by this train. The others are kept for the wheels that follow,
    // so each column is solved once per train, not once per wheel.
    for (int slot = 0; slot < slots; ++slot) {
      if (slot_dof_[slot] >= 0 && slot_dof_[slot] < rear_dof_) release(slot);
    }
  }
  if (free_slots_.empty() && cacheBytes() + chunkBytes() > cache_budget_bytes_) {
    // Over the memory budget (a long train on a long bridge): free the columns no wheel has
    // used for a few steps, to be solved again when the next wheel comes.
    for (int slot = 0; slot < slots; ++slot) {
      if (slot_dof_[slot] >= 0 && step_ - slot_last_used_[slot] > kKeepSteps) release(slot);
    }
  }
  if (free_slots_.empty()) addChunk();  // no column moves
  const int slot = free_slots_.back();
  free_slots_.pop_back();
  return slot;
}

int WoodburyBridgeSolver::column(int dof) {
  int slot = slot_of_dof_[dof];
  if (slot < 0) {
    // Wheels move towards +x and a line's DOFs are numbered along it: a wheel that needs the
    // column of `dof` will soon need those after it. Solving several right-hand sides at once
    // costs a fraction per column of solving them one by one (each entry of the factor is read
    // once for all). Always kPrefetchColumns right-hand sides (zero ones past the last DOF), so
    // the solve's work space keeps its size.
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
      std::copy_n(block_cols_.col(c).data(), n_, columnData(s));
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
    for (int p = 0; p < 4; ++p)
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
  // Slots after every miss is solved: a miss may grow the pool, never move a cached column.
  for (Term& t : terms_) t.slot = column(t.dof);
  const std::vector<InterpolationRow>& vr = v_rows ? *v_rows : rows;
  const int nv = v_rows ? static_cast<int>(vr.size()) : na;
  if (v_rows) {
    // V Z (m x n_wheels), read from the same columns at V's DOFs (those of the wheels'
    // elements).
    v_terms_.clear();
    for (int k = 0; k < nv; ++k)
      for (int p = 0; p < 4; ++p)
        if (vr[k].dof[p] >= 0) v_terms_.push_back({-1, vr[k].dof[p], vr[k].weight[p], k});
    nz_.setZero(nv, na);
    for (const Term& ti : v_terms_) {
      for (const Term& tj : terms_) {
        nz_(ti.wheel, tj.wheel) += ti.w * tj.w * columnData(tj.slot)[ti.dof];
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
            acc += ti.w * tj.w * columnData(tj.slot)[ti.dof];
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
