// Solves the coupled bridge step (Khat_b + N^T S N) d = b + N^T h, where the contact terms of the
// wheels on the structure form a low-rank correction of the constant effective matrix.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <unordered_map>
#include <vector>

#include "vbi_monitor/core/fem/sparse_cholesky.h"
#include "vbi_monitor/core/fem/structural_model.h"

namespace vbi {

enum class CouplingSolver {
  /// Factor Khat_b once; the wheels enter through the Woodbury identity
  /// (K + N^T S N)^-1 = K^-1 - Z (I + S N Z)^-1 S N K^-1, Z = K^-1 N^T, with the columns of K^-1
  /// at the DOFs under the wheels cached as the wheels move: about one triangular-solve pair a
  /// step, plus O(n n_wheels) dense work.
  kFactorOnce,
  /// Assemble and factor Khat_b + N^T S N at every step, as a finite-element package does for a
  /// user element: the baseline.
  kRefactorEveryStep,
};

class BridgeSolver {
 public:
  BridgeSolver(const SparseMatrix& effective_matrix, CouplingSolver mode);

  /// rows: one interpolation row per wheel (all dof < 0 for a wheel off the structure);
  /// s: contact stiffness (n_wheels x n_wheels); h: contact load (n_wheels).
  Eigen::VectorXd solve(const Eigen::VectorXd& b, const std::vector<InterpolationRow>& rows,
                        const Eigen::MatrixXd& s, const Eigen::VectorXd& h);

  CouplingSolver mode() const { return mode_; }
  /// One forward/backward solve with the constant factor (the floor of a step's cost).
  Eigen::VectorXd solveBase(const Eigen::VectorXd& b) const { return factor_.solve(b); }
  int cachedColumns() const { return static_cast<int>(columns_.size()); }
  long columnSolves() const { return column_solves_; }
  /// Block solves made for the columns (each solves up to kPrefetchColumns at once).
  long blockSolves() const { return block_solves_; }
  static constexpr int kPrefetchColumns = 8;
  static constexpr long kPrefetchGrace = 2000;  ///< steps a prefetched column waits for use

 private:
  const Eigen::VectorXd& column(int dof);
  void evictOldColumns();

  SparseMatrix k_;
  CouplingSolver mode_;
  SparseCholesky factor_;
  struct Column {
    Eigen::VectorXd values;
    long last_used = 0;
  };
  std::unordered_map<int, Column> columns_;
  long step_ = 0;
  long column_solves_ = 0;
  long block_solves_ = 0;
  std::vector<Eigen::Triplet<double>> k_triplets_;  // for the refactor baseline
};

}  // namespace vbi
