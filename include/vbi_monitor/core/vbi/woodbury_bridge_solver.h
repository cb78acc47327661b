// The factor-once coupling solver: Khat_b is factored once and the wheels enter each step as a
// low-rank (Woodbury) correction built from cached columns of Khat_b^-1.
#pragma once

#include <unordered_map>

#include "vbi_monitor/core/fem/sparse_cholesky.h"
#include "vbi_monitor/core/vbi/bridge_solver.h"

namespace vbi {

class WoodburyBridgeSolver : public BridgeSolver {
 public:
  /// Factors the effective matrix (throws std::runtime_error if it is not SPD).
  explicit WoodburyBridgeSolver(const SparseMatrix& effective_matrix);

  Eigen::VectorXd solve(const Eigen::VectorXd& b, const std::vector<InterpolationRow>& rows,
                        const Eigen::MatrixXd& s, const Eigen::VectorXd& h) override;
  Eigen::VectorXd solveBase(const Eigen::VectorXd& b) const override { return factor_.solve(b); }
  CouplingSolver mode() const override { return CouplingSolver::kFactorOnce; }
  int cachedColumns() const override { return static_cast<int>(columns_.size()); }
  long columnSolves() const override { return column_solves_; }
  long blockSolves() const override { return block_solves_; }

  static constexpr int kPrefetchColumns = 8;    ///< columns solved together on a cache miss
  static constexpr long kPrefetchGrace = 2000;  ///< steps a prefetched column waits for use

 private:
  /// Column `dof` of Khat_b^-1, from the cache or solved (with the next ones) on a miss.
  const Eigen::VectorXd& column(int dof);
  void evictOldColumns();

  int n_;
  SparseCholesky factor_;
  struct Column {
    Eigen::VectorXd values;
    long last_used = 0;
  };
  std::unordered_map<int, Column> columns_;
  long step_ = 0;
  long column_solves_ = 0;
  long block_solves_ = 0;
};

}  // namespace vbi
