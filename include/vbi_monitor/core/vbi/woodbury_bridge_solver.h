// The factor-once coupling solver: Khat_b is factored once and the wheels enter each step as a
// low-rank (Woodbury) correction built from cached columns of Khat_b^-1.
#pragma once

#include <vector>

#include "vbi_monitor/core/fem/sparse_cholesky.h"
#include "vbi_monitor/core/vbi/bridge_solver.h"

namespace vbi {

class WoodburyBridgeSolver : public BridgeSolver {
 public:
  /// Factors the effective matrix (throws std::runtime_error if it is not SPD).
  explicit WoodburyBridgeSolver(const SparseMatrix& effective_matrix);
  /// With a copy of a factor of the effective matrix made once (a simplicial SparseCholesky),
  /// e.g. one factor shared by the runs of a speed sweep: no factorisation here.
  explicit WoodburyBridgeSolver(const SparseCholesky& factor);

  void solveInto(const Eigen::VectorXd& b, const std::vector<InterpolationRow>& rows,
                 const Eigen::MatrixXd& s, const Eigen::VectorXd& h, Eigen::VectorXd& d) override;
  Eigen::VectorXd solveBase(const Eigen::VectorXd& b) const override { return factor_.solve(b); }
  CouplingSolver mode() const override { return CouplingSolver::kFactorOnce; }
  int cachedColumns() const override { return cached_; }
  long columnSolves() const override { return column_solves_; }
  long blockSolves() const override { return block_solves_; }

  static constexpr int kPrefetchColumns = 8;    ///< columns solved together on a cache miss
  static constexpr long kPrefetchGrace = 2000;  ///< steps a prefetched column waits for use
  static constexpr long kKeepSteps = 4;         ///< steps an unused column is kept

 private:
  /// Slot (column of pool_) holding column `dof` of Khat_b^-1, solved (with the next ones) on a
  /// miss.
  int column(int dof);
  /// A free slot: frees the columns no wheel used for kKeepSteps steps, grows the pool if none.
  int freeSlot();

  int n_;
  SparseCholesky factor_;
  // The column cache: pool_.col(slot) = column slot_dof_[slot] of Khat_b^-1 (-1: free).
  Eigen::MatrixXd pool_;
  std::vector<int> slot_of_dof_;  // n_, -1 if not cached
  std::vector<int> slot_dof_;
  std::vector<long> slot_last_used_;
  std::vector<int> free_slots_;
  int cached_ = 0;
  Eigen::MatrixXd block_rhs_;  // n_ x kPrefetchColumns, zero between misses
  Eigen::MatrixXd block_cols_;  // their solutions
  long step_ = 0;
  long column_solves_ = 0;
  long block_solves_ = 0;
  // Per-step work space, kept so a step does not allocate.
  struct Term {
    int slot;
    int dof;
    double w;
    int wheel;
  };
  std::vector<Term> terms_;
  Eigen::VectorXd rhs_, y_, ny_, sny_, c_;
  Eigen::MatrixXd nz_, small_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace vbi
