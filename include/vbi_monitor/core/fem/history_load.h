// The structure's step right-hand side from its history, M h_m + C h_c + K h_k (HHT-alpha and
// Newmark both have this form), in one pass over the rows.
#pragma once

#include <Eigen/Core>
#include <Eigen/Sparse>

namespace vbi {

/// Keeps row-major copies of a structure's M, C and K, so each entry of the result is a gather
/// sum_j A_ij h_j over row i, kept in a register: Eigen's column-major product scatters, loading
/// and storing the result for every entry (a third of a coupled step went there). The sums are
/// taken in the order Eigen's `r = M h_m; r += C h_c; r += K h_k` takes them (each row: M's
/// entries by ascending column, then C's, then K's), so the result is the same to the last bit.
class HistoryLoad {
 public:
  HistoryLoad() = default;
  /// Throws std::invalid_argument if the matrices are not square and of one size.
  HistoryLoad(const Eigen::SparseMatrix<double>& mass, const Eigen::SparseMatrix<double>& damping,
              const Eigen::SparseMatrix<double>& stiffness);

  /// r = M h_m + C h_c (+ K h_k if with_stiffness: Newmark has no stiffness term). r is resized
  /// to the size of the matrices (no allocation once it has that size); it may not alias h_*.
  void evaluate(const Eigen::VectorXd& h_m, const Eigen::VectorXd& h_c,
                const Eigen::VectorXd& h_k, bool with_stiffness, Eigen::VectorXd& r) const;

 private:
  using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  RowMajorMatrix m_, c_, k_;
};

}  // namespace vbi
