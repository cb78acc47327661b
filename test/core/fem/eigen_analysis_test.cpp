// Verification of the eigen-analysis: simply supported beam frequencies against the closed form,
// the sparse (Spectra + CHOLMOD shift-invert) path against the dense one, M-orthonormal shapes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vbi_monitor/core/fem/eigen_analysis.h"
#include "vbi_monitor/core/fem/structural_model.h"

namespace vbi {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct SimplySupportedBeam {
  double e = 2.87e9, i = 2.90, m = 2303.0, l = 25.0;  // the paper's sprung-mass beam (3.1)
  int elements = 100;
  StructuralModel model;
  int line = 0;
  SimplySupportedBeam() {
    line = model.addLine("beam", 0.0, l, elements, {e, i, m});
    model.addSupport({line, 0.0}, SupportType::kPinned);
    model.addSupport({line, l}, SupportType::kRoller);
    model.assemble();
  }
  double exactHz(int n) const {
    return std::pow(n * kPi / l, 2) * std::sqrt(e * i / m) / (2.0 * kPi);
  }
};

TEST(EigenAnalysis, SimplySupportedBeamFrequenciesMatchClosedForm) {
  SimplySupportedBeam beam;
  EigenAnalysisOptions o;
  o.num_modes = 5;
  const ModalResult r = computeModes(beam.model.stiffnessMatrix(), beam.model.massMatrix(), o);
  ASSERT_EQ(r.frequencies_hz.size(), 5);
  for (int n = 1; n <= 5; ++n) {
    const double exact = beam.exactHz(n);
    const double f = r.frequencies_hz[n - 1];
    // Brief: 0.5%. Hermitian cubics with consistent mass err by (n pi h / L)^4 / 1440, which
    // for n = 5, h = L/100 is 4.2e-7 (measured: 4.2e-7; mode 1: 8e-9, the dense solver's
    // rounding). 1e-6 is asserted as well: it catches e.g. a lumped or mis-integrated mass
    // matrix, which errs by 1e-4 or more here.
    EXPECT_NEAR(f, exact, 5e-3 * exact) << "mode " << n;
    EXPECT_NEAR(f, exact, 1e-6 * exact) << "mode " << n;
    // Conforming Rayleigh-Ritz discretisation: frequencies are upper bounds (slack: rounding).
    EXPECT_GT(f, exact * (1.0 - 1e-12)) << "mode " << n;
    std::printf("[measured] mode %d: %.6f Hz, exact %.6f Hz, rel err %.2e\n", n, f, exact,
                (f - exact) / exact);
  }
  // f1 of this beam is 4.78 Hz (the value the paper's figures imply).
  EXPECT_NEAR(r.frequencies_hz[0], 4.78, 0.01);
}

TEST(EigenAnalysis, SparseShiftInvertPathAgreesWithDensePath) {
  SimplySupportedBeam beam;
  const SparseMatrix& k = beam.model.stiffnessMatrix();
  const SparseMatrix& m = beam.model.massMatrix();
  EigenAnalysisOptions dense_opt, sparse_opt;
  dense_opt.num_modes = sparse_opt.num_modes = 8;
  sparse_opt.dense_limit = 0;  // force Spectra + CHOLMOD
  const ModalResult d = computeModes(k, m, dense_opt);
  const ModalResult s = computeModes(k, m, sparse_opt);
  ASSERT_EQ(d.frequencies_hz.size(), 8);
  ASSERT_EQ(s.frequencies_hz.size(), 8);
  const Eigen::MatrixXd md(m);
  double max_f = 0.0, max_o = 0.0;
  for (int i = 0; i < 8; ++i) {
    // Spectra's tolerance is 1e-10 on the Ritz values; 1e-6 (the brief) leaves a wide margin
    // yet fails on any wrong or missing mode (neighbouring modes differ by > 20%).
    EXPECT_NEAR(s.frequencies_hz[i], d.frequencies_hz[i], 1e-6 * d.frequencies_hz[i]) << i;
    // Shapes agree up to sign: |phi_s^T M phi_d| = 1 for M-normalised, equal modes (1e-6).
    const double overlap = s.shapes.col(i).dot(md * d.shapes.col(i));
    EXPECT_NEAR(std::abs(overlap), 1.0, 1e-6) << i;
    max_f =
        std::max(max_f, std::abs(s.frequencies_hz[i] - d.frequencies_hz[i]) / d.frequencies_hz[i]);
    max_o = std::max(max_o, std::abs(std::abs(overlap) - 1.0));
  }
  std::printf("[measured] sparse vs dense: frequency rel %.2e, |overlap| - 1 %.2e\n", max_f, max_o);
}

TEST(EigenAnalysis, ModeShapesAreMassOrthonormalOnBothPaths) {
  SimplySupportedBeam beam;
  const SparseMatrix& k = beam.model.stiffnessMatrix();
  const SparseMatrix& m = beam.model.massMatrix();
  const Eigen::MatrixXd md(m), kd(k);
  for (int limit : {400, 0}) {
    EigenAnalysisOptions o;
    o.num_modes = 6;
    o.dense_limit = limit;
    const ModalResult r = computeModes(k, m, o);
    const Eigen::MatrixXd gram = r.shapes.transpose() * md * r.shapes;
    double max_k_err = 0.0;
    // Both solvers normalise against M; orthogonality holds to the solver precision.
    // 1e-8 is far from any unnormalised (O(1e-2) for this mass) or non-orthogonal result.
    const double gram_err = (gram - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff();
    EXPECT_LT(gram_err, 1e-8) << "dense_limit " << limit;
    // And Phi^T K Phi = diag(omega^2). The dense solver reduces to a standard problem via the
    // Cholesky factor of M, so its eigenvalues carry an absolute error ~ eps lambda_max
    // (lambda_max ~ 7e11 with h = 0.25 m), i.e. ~1.6e-7 of lambda_1: 1e-6 relative.
    const Eigen::MatrixXd kk = r.shapes.transpose() * kd * r.shapes;
    for (int i = 0; i < 6; ++i) {
      const double w2 = std::pow(2.0 * kPi * r.frequencies_hz[i], 2);
      EXPECT_NEAR(kk(i, i), w2, 1e-6 * w2) << i;
      for (int j = 0; j < i; ++j) EXPECT_LT(std::abs(kk(i, j)), 1e-6 * w2) << i << "," << j;
      max_k_err = std::max(max_k_err, std::abs(kk(i, i) - w2) / w2);
    }
    // The first shape is the half sine: its largest vertical entry is at midspan.
    const int mid = beam.model.nodeVerticalDof({beam.line, 0.5 * beam.l});
    Eigen::Index arg = 0;
    r.shapes.col(0).cwiseAbs().maxCoeff(&arg);
    EXPECT_EQ(arg, mid);
    const InterpolationRow row = beam.model.interpolate({beam.line, 0.5 * beam.l});
    // Mass-normalised half sine: amplitude sqrt(2 / (m L)) at midspan (modal mass m L / 2),
    // to 1e-6 (the FE mode's deviation from the sine is ~(pi h / L)^4).
    const double amp = std::sqrt(2.0 / (beam.m * beam.l));
    EXPECT_NEAR(std::abs(row.dot(r.shapes.col(0))), amp, 1e-6 * amp);
    std::printf(
        "[measured] dense_limit %d: |Phi^T M Phi - I| %.2e, Phi^T K Phi diag rel %.2e, "
        "midspan amplitude rel %.2e\n",
        limit, gram_err, max_k_err, std::abs(std::abs(row.dot(r.shapes.col(0))) - amp) / amp);
  }
}

TEST(EigenAnalysis, RejectsMismatchedMatrices) {
  SimplySupportedBeam beam;
  SparseMatrix small(3, 3);
  EXPECT_THROW(computeModes(beam.model.stiffnessMatrix(), small), std::invalid_argument);
  EigenAnalysisOptions o;
  o.num_modes = 0;
  EXPECT_THROW(computeModes(beam.model.stiffnessMatrix(), beam.model.massMatrix(), o),
               std::invalid_argument);
}

}  // namespace
}  // namespace vbi
