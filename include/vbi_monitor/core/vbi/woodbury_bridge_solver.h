// The factor-once coupling solver: Khat_b is factored once and the wheels enter each step as a
// low-rank (Woodbury) correction built from cached columns of Khat_b^-1.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "vbi_monitor/core/fem/sparse_cholesky.h"
#include "vbi_monitor/core/vbi/bridge_solver.h"

namespace vbi {

class WoodburyBridgeSolver : public BridgeSolver {
 public:
  /// Factors the effective matrix (throws std::runtime_error if it is not SPD).
  /// Columns of Khat_b^-1 are kept for every wheel still to pass while they fit in
  /// cache_budget_bytes; beyond it, only those used in the last few steps.
  explicit WoodburyBridgeSolver(const SparseMatrix& effective_matrix,
                                std::size_t cache_budget_bytes = kDefaultCacheBudgetBytes);
  /// With a copy of a factor of the effective matrix made once (a simplicial SparseCholesky),
  /// e.g. one factor shared by the runs of a speed sweep: no factorisation here.
  explicit WoodburyBridgeSolver(const SparseCholesky& factor,
                                std::size_t cache_budget_bytes = kDefaultCacheBudgetBytes);

  Eigen::VectorXd solveBase(const Eigen::VectorXd& b) const override { return factor_.solve(b); }
  CouplingSolver mode() const override { return CouplingSolver::kFactorOnce; }
  /// Grows the cache to `columns` (in whole blocks, within the memory budget).
  void reserveColumns(int columns) override;
  int cachedColumns() const override { return cached_; }
  long columnSolves() const override { return column_solves_; }
  long blockSolves() const override { return block_solves_; }

  /// Memory the column cache may take before it frees columns wheels still need: 512 MiB (the
  /// viaduct under four cars needs about 45 MB, under HSLM-A1's 50 axles about 220 MB).
  static constexpr std::size_t kDefaultCacheBudgetBytes = std::size_t{512} << 20;
  std::size_t cacheBytes() const;  ///< memory of the column cache now
  static constexpr int kPrefetchColumns = 8;    ///< columns solved together on a cache miss
  static constexpr long kPrefetchGrace = 2000;  ///< steps a prefetched column waits for use
  static constexpr long kKeepSteps = 4;         ///< steps an unused column is kept

 private:
  /// The step (K + N^T S V) d = b + N^T h; V = N if v_rows is null.
  void solveWith(const Eigen::VectorXd& b, const std::vector<InterpolationRow>& rows,
                 const Eigen::MatrixXd& s, const std::vector<InterpolationRow>* v_rows,
                 const Eigen::VectorXd& h, Eigen::VectorXd& d) override;
  /// Slot (of the column cache) holding column `dof` of Khat_b^-1, solved (with the next ones,
  /// into one block) on a miss.
  int column(int dof);
  /// A block with no column in it: frees the columns behind every wheel, then (over the memory
  /// budget) those no wheel used for kKeepSteps steps, and grows the cache if none is free.
  int freeBlock();
  void addBlock();
  void releaseSlot(int slot);
  std::size_t blockBytes() const {
    return sizeof(double) * static_cast<std::size_t>(n_) * kPrefetchColumns;
  }
  /// Entry `row` of the cached column in `slot`. The cache is a list of blocks of
  /// kPrefetchColumns columns (the columns solved together), stored row by row: the entries of
  /// one row for the block's columns side by side, so the few entries a pair of wheels needs
  /// (consecutive DOFs under each) share cache lines.
  double value(int slot, int row) const {
    return blocks_[slot / kPrefetchColumns][static_cast<std::size_t>(row) * kPrefetchColumns +
                                           slot % kPrefetchColumns];
  }

  int n_;
  std::size_t cache_budget_bytes_;
  SparseCholesky factor_;
  // The column cache: slot = block * kPrefetchColumns + lane holds column slot_dof_[slot] of
  // Khat_b^-1 (-1: free). Blocks are allocated one by one, so growing the cache moves nothing.
  std::vector<std::unique_ptr<double[]>> blocks_;
  std::vector<int> block_live_;   // columns held by each block
  std::vector<int> free_blocks_;  // blocks holding none
  int rear_dof_ = 0;  // the smallest DOF under a wheel in this step
  std::vector<int> slot_of_dof_;  // n_, -1 if not cached
  std::vector<int> slot_dof_;
  std::vector<long> slot_last_used_;
  int cached_ = 0;
  Eigen::MatrixXd block_rhs_;  // n_ x kPrefetchColumns, zero between misses
  long step_ = 0;
  long column_solves_ = 0;
  long block_solves_ = 0;
  // Per-step work space, kept so a step does not allocate.
  struct Term {
    int slot;
    int dof;
    double w;
    int wheel;  // index into active_
  };
  std::vector<Term> terms_;
  std::vector<int> active_;  // wheels with contact stiffness (Term::wheel indexes this)
  std::vector<int> term_begin_;  // terms_ of active wheel a: [term_begin_[a], term_begin_[a + 1])
  Eigen::MatrixXd s_active_;
  std::vector<Term> v_terms_;  // of V's rows (wheel = row of V), when V is not N
  Eigen::VectorXd rhs_, y_, ny_, sny_, c_;
  Eigen::MatrixXd nz_, small_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace vbi
