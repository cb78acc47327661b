// Eigen-analysis of the bridge model: K phi = omega^2 M phi, lowest modes.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>

namespace vbi {

struct ModalResult {
  Eigen::VectorXd frequencies_hz;  ///< ascending, Hz
  Eigen::MatrixXd shapes;          ///< one mass-normalised mode shape per column (reduced DOFs)
};

struct EigenAnalysisOptions {
  int num_modes = 10;
  /// Shift sigma (rad^2/s^2) of the shift-invert transformation: the modes found are those
  /// nearest sigma. A small negative value keeps K - sigma M positive definite.
  double shift = -1.0;
  /// Up to this many DOFs the dense generalised solver is used (exact, all modes).
  int dense_limit = 400;
};

/// Lowest modes. Large models use Spectra's SymGEigsShiftSolver in shift-invert mode with the
/// CHOLMOD factor of K - sigma M; small ones a dense generalised eigen-solver.
/// Throws std::runtime_error if the iteration does not converge.
ModalResult computeModes(const Eigen::SparseMatrix<double>& stiffness,
                         const Eigen::SparseMatrix<double>& mass,
                         const EigenAnalysisOptions& options = {});

}  // namespace vbi
