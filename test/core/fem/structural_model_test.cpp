// Verification of the assembled bridge model: symmetry, rigid-body modes, static deflections
// against beam theory, discrete springs / masses / dashpots, Rayleigh damping.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <cmath>

#include "vbi_monitor/core/fem/eigen_analysis.h"
#include "vbi_monitor/core/fem/structural_model.h"

namespace vbi {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The sprung-mass beam of the paper (section 3.1): EI = 8.323e9 N m^2.
const BeamSection kSection{2.87e9, 2.90, 2303.0};

Eigen::MatrixXd dense(const SparseMatrix& a) { return Eigen::MatrixXd(a); }

double relativeAsymmetry(const SparseMatrix& a) {
  const Eigen::MatrixXd d = dense(a);
  return (d - d.transpose()).norm() / d.norm();
}

/// Adds -P (downward) at point p to the load vector through the interpolation row.
void addDownwardPointLoad(const StructuralModel& model, const LinePoint& p, double load,
                          Eigen::VectorXd& f) {
  model.interpolate(p).scatterAdd(-load, f);
}

Eigen::VectorXd solveStatic(const StructuralModel& model, const Eigen::VectorXd& f) {
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(model.stiffnessMatrix());
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  return ldlt.solve(f);
}

TEST(StructuralModel, AssembledMatricesAreSymmetric) {
  // Two lines, a clamp, a pin, a spring between lines, a spring to ground off a node, a point
  // mass off a node and a dashpot: every assembly path contributes.
  StructuralModel model;
  const int girder = model.addLine("girder", 0.0, 20.0, 8, kSection);
  const int rail = model.addLine("rail", -5.0, 30.0, 12, {2e11, 3.217e-5, 60.6});
  model.addSupport({girder, 0.0}, SupportType::kClamped);
  model.addSupport({girder, 20.0}, SupportType::kPinned);
  model.addSpringDashpot({{rail, 3.3}, LinePoint{girder, 3.3}, 5e8, 1e4});
  model.addSpringDashpot({{rail, -5.0}, std::nullopt, 1e8, 2e3});
  model.addSpringDashpot({{rail, 25.0}, std::nullopt, 1e8, 2e3});
  model.addPointMass({{girder, 7.1}, 1500.0});
  model.setRayleighDamping(0.3, 1e-3);
  model.assemble();
  // Symmetry is exact up to the rounding of the triplet sums (each pair (i,j), (j,i) is summed
  // from the same products): 1e-14 relative leaves room only for that rounding.
  EXPECT_LT(relativeAsymmetry(model.stiffnessMatrix()), 1e-14);
  EXPECT_LT(relativeAsymmetry(model.massMatrix()), 1e-14);
  EXPECT_LT(relativeAsymmetry(model.dampingMatrix()), 1e-14);
  // 2 x (9 + 13) nodal DOFs, minus w and theta at the clamp, minus w at the pin.
  EXPECT_EQ(model.numDofs(), 2 * (9 + 13) - 3);
}

TEST(StructuralModel, FreeFreeLineHasTranslationAndRotationRigidBodyModes) {
  StructuralModel model;
  // Non-uniform spacing so the check does not rely on equal elements.
  const int line = model.addLine("free", {0.0, 1.0, 2.5, 4.0, 7.0, 8.0, 10.0},
                                 std::vector<BeamSection>(6, kSection));
  model.assemble();
  ASSERT_EQ(model.numDofs(), 14);
  const auto& xs = model.lines()[line].node_x;
  Eigen::VectorXd translation = Eigen::VectorXd::Zero(14), rotation = translation;
  for (int i = 0; i < 7; ++i) {
    const int w = model.reducedIndex(2 * i), th = model.reducedIndex(2 * i + 1);
    translation[w] = 1.0;
    // Rigid rotation w = -x phi with theta = -dw/dx = phi (phi = 1).
    rotation[w] = -xs[i];
    rotation[th] = 1.0;
  }
  const Eigen::MatrixXd k = dense(model.stiffnessMatrix());
  // Zero strain energy up to rounding: |K u| / (|K| |u|) ~ 1e-16 per entry; 1e-12 is slack
  // for the sum over 14 DOFs, while any wrong sign in a rotation entry gives O(1).
  EXPECT_LT((k * translation).norm() / (k.norm() * translation.norm()), 1e-12);
  EXPECT_LT((k * rotation).norm() / (k.norm() * rotation.norm()), 1e-12);
  // Exactly two zero eigenvalues (singular values of the symmetric K, sorted descending): the
  // third smallest is a bending stiffness, ~1e-4 of the largest here.
  Eigen::JacobiSVD<Eigen::MatrixXd, Eigen::NoQRPreconditioner> svd(k);  // K is square
  const Eigen::VectorXd sv = svd.singularValues();
  EXPECT_LT(sv[12], 1e-12 * sv[0]);
  EXPECT_GT(sv[11], 1e-6 * sv[0]);
  // The consistent mass reproduces the total mass for a rigid translation (exact integration).
  const double total = kSection.mass_per_length * 10.0;
  EXPECT_NEAR(translation.dot(dense(model.massMatrix()) * translation), total, 1e-12 * total);
}

TEST(StructuralModel, SimplySupportedMidspanDeflectionMatchesBeamTheory) {
  const double l = 25.0, p = 1e5;
  const double ei = kSection.bendingStiffness();
  const double exact = -p * l * l * l / (48.0 * ei);
  // Even element count: the load sits on a node, where the Hermitian element is exact.
  // 0.1% is the brief's acceptance; rounding alone would allow 1e-10.
  for (int elements : {2, 10, 100}) {
    StructuralModel model;
    const int line = model.addLine("beam", 0.0, l, elements, kSection);
    model.addSupport({line, 0.0}, SupportType::kPinned);
    model.addSupport({line, l}, SupportType::kRoller);
    model.assemble();
    Eigen::VectorXd f = Eigen::VectorXd::Zero(model.numDofs());
    addDownwardPointLoad(model, {line, 0.5 * l}, p, f);
    const Eigen::VectorXd d = solveStatic(model, f);
    const double w = model.interpolate({line, 0.5 * l}).dot(d);
    EXPECT_NEAR(w, exact, 1e-3 * std::abs(exact)) << elements << " elements";
    EXPECT_NEAR(w, exact, 1e-9 * std::abs(exact)) << elements << " elements (nodally exact)";
    // End rotation theta = -dw/dx: the beam sags, so at x = 0 dw/dx < 0 and theta > 0;
    // |theta| = P L^2 / (16 EI).
    const double theta0 = -model.interpolate({line, 0.0}, 1).dot(d);
    EXPECT_NEAR(theta0, p * l * l / (16.0 * ei), 1e-9 * p * l * l / (16.0 * ei));
  }
  // Odd element count: the load is inside an element; the consistent load still gives exact
  // nodal values, the cubic interpolant in the loaded element misses a clamped-clamped
  // bubble of P h^3/(192 EI), i.e. (h/L)^3/4 = 1.9e-4 of the peak for 11 elements: < 0.1%.
  StructuralModel model;
  const int line = model.addLine("beam", 0.0, l, 11, kSection);
  model.addSupport({line, 0.0}, SupportType::kPinned);
  model.addSupport({line, l}, SupportType::kRoller);
  model.assemble();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.numDofs());
  addDownwardPointLoad(model, {line, 0.5 * l}, p, f);
  const double w = model.interpolate({line, 0.5 * l}).dot(solveStatic(model, f));
  EXPECT_NEAR(w, exact, 1e-3 * std::abs(exact));
}

TEST(StructuralModel, CantileverTipDeflectionMatchesBeamTheory) {
  const double l = 12.0, p = 2e4;
  const double ei = kSection.bendingStiffness();
  StructuralModel model;
  const int line = model.addLine("cantilever", 0.0, l, 16, kSection);
  model.addSupport({line, 0.0}, SupportType::kClamped);
  model.assemble();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.numDofs());
  addDownwardPointLoad(model, {line, l}, p, f);
  const Eigen::VectorXd d = solveStatic(model, f);
  const double exact_w = -p * l * l * l / (3.0 * ei);
  const double exact_theta = p * l * l / (2.0 * ei);  // dw/dx < 0 at the tip: theta > 0
  // Brief: 0.1%; the nodal solution is exact, so the assertion is kept at rounding level
  // (1e-9), which also guards the sign convention of theta.
  EXPECT_NEAR(model.interpolate({line, l}).dot(d), exact_w, 1e-9 * std::abs(exact_w));
  EXPECT_NEAR(-model.interpolate({line, l}, 1).dot(d), exact_theta, 1e-9 * exact_theta);
  // Quarter point: w(x) = -P x^2 (3L - x) / (6 EI), exact (cubic) inside an element too.
  const double x = 0.25 * l + 0.1;
  const double exact_x = -p * x * x * (3.0 * l - x) / (6.0 * ei);
  EXPECT_NEAR(model.interpolate({line, x}).dot(d), exact_x, 1e-9 * std::abs(exact_x));
}

TEST(StructuralModel, SpringToGroundAndPointMassEnterThroughShapeFunctions) {
  // A free-free beam on two very soft end springs: the matrix difference with and without
  // the extras must be exactly k N^T N (spring) and m N^T N (mass).
  const double k_soft = 1e3, k_mid = 3e6, c_mid = 4e3, mass = 2500.0;
  auto build = [&](bool extras) {
    StructuralModel model;
    const int line = model.addLine("beam", 0.0, 10.0, 5, kSection);
    model.addSpringDashpot({{line, 0.0}, std::nullopt, k_soft, 0.0});
    model.addSpringDashpot({{line, 10.0}, std::nullopt, k_soft, 0.0});
    if (extras) {
      model.addSpringDashpot({{line, 3.0}, std::nullopt, k_mid, c_mid});  // inside element 1
      model.addPointMass({{line, 7.5}, mass});                            // inside element 3
    }
    model.assemble();
    return model;
  };
  StructuralModel plain = build(false), with = build(true);
  // The soft springs alone: exactly k_soft on the end w DOFs of the free-free K.
  StructuralModel bare;
  bare.addLine("beam", 0.0, 10.0, 5, kSection);
  bare.assemble();
  const Eigen::MatrixXd dk_soft = dense(plain.stiffnessMatrix()) - dense(bare.stiffnessMatrix());
  Eigen::MatrixXd expect_soft = Eigen::MatrixXd::Zero(12, 12);
  expect_soft(0, 0) = k_soft;
  expect_soft(10, 10) = k_soft;
  // Entries of K reach 12 EI/h^3 = 1.2e10, whose rounding (ulp 2e-6) the difference inherits:
  // 1e-14 of max|K| (1.2e-4 N/m, 1e-7 of k_soft) is about 50 ulps.
  const double k_tol = 1e-14 * dense(bare.stiffnessMatrix()).cwiseAbs().maxCoeff();
  EXPECT_LT((dk_soft - expect_soft).cwiseAbs().maxCoeff(), k_tol);
  // A soft spring makes the otherwise singular K positive definite.
  Eigen::LLT<Eigen::MatrixXd> llt(dense(plain.stiffnessMatrix()));
  EXPECT_EQ(llt.info(), Eigen::Success);

  const InterpolationRow rs = with.interpolate({0, 3.0});
  const InterpolationRow rm = with.interpolate({0, 7.5});
  Eigen::MatrixXd expect_k = Eigen::MatrixXd::Zero(12, 12), expect_m = expect_k,
                  expect_c = expect_k;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      expect_k(rs.dof[i], rs.dof[j]) += k_mid * rs.weight[i] * rs.weight[j];
      expect_c(rs.dof[i], rs.dof[j]) += c_mid * rs.weight[i] * rs.weight[j];
      expect_m(rm.dof[i], rm.dof[j]) += mass * rm.weight[i] * rm.weight[j];
    }
  // Tolerances: the rounding of the entries they are added to (k_tol above; masses and
  // dashpots: 1e-12 of the added value, entries being of the same order).
  EXPECT_LT((dense(with.stiffnessMatrix()) - dense(plain.stiffnessMatrix()) - expect_k)
                .cwiseAbs()
                .maxCoeff(),
            k_tol);
  EXPECT_LT((dense(with.massMatrix()) - dense(plain.massMatrix()) - expect_m).cwiseAbs().maxCoeff(),
            1e-12 * mass * 10.0);
  EXPECT_LT((dense(with.dampingMatrix()) - expect_c).cwiseAbs().maxCoeff(), 1e-12 * c_mid);
  // Hand check of one entry: at x = 3 in element [2, 4], s = 1/2, N1 = N3 = 1/2, so the spring
  // adds k/4 to w(2 m)-w(2 m), w(4 m)-w(4 m) and the coupling term.
  EXPECT_NEAR(expect_k(2, 2), 0.25 * k_mid, 1e-9 * k_mid);
  EXPECT_NEAR(expect_k(2, 4), 0.25 * k_mid, 1e-9 * k_mid);
  // Total translational mass grows by the point mass (partition of unity of N1 + N3).
  Eigen::VectorXd t = Eigen::VectorXd::Zero(12);
  for (int i = 0; i < 6; ++i) t[2 * i] = 1.0;
  EXPECT_NEAR(t.dot(dense(with.massMatrix()) * t), 2303.0 * 10.0 + mass, 1e-9 * mass);
  // The beam on soft springs: its bounce frequency sqrt(2 k / (m L)) is far below the first
  // bending mode. The bending admixture shifts omega^2 by ~ omega_b^2 / omega_bend^2 = 5e-7
  // relative, the dense solver's rounding by ~1e-8 of it: 1e-5 on the frequency.
  const ModalResult modes = computeModes(plain.stiffnessMatrix(), plain.massMatrix(), {3});
  const double f_bounce = std::sqrt(2.0 * k_soft / (2303.0 * 10.0)) / (2.0 * kPi);
  EXPECT_NEAR(modes.frequencies_hz[0], f_bounce, 1e-5 * f_bounce);
}

TEST(StructuralModel, SpringBetweenTwoLinesCouplesTheirDofs) {
  const double k = 7e7;
  auto build = [&](bool spring) {
    StructuralModel model;
    const int a = model.addLine("rail", 0.0, 4.0, 2, kSection);
    const int b = model.addLine("slab", 0.0, 4.0, 2, kSection);
    if (spring) model.addSpringDashpot({{a, 2.0}, LinePoint{b, 2.0}, k, 0.0});
    model.assemble();
    return model;
  };
  StructuralModel plain = build(false), with = build(true);
  const Eigen::MatrixXd dk = dense(with.stiffnessMatrix()) - dense(plain.stiffnessMatrix());
  // Nodes at x = 2 m: rail node 1 (global DOF 2), slab node 4 (global DOF 8): k [1 -1; -1 1].
  const int ra = with.reducedIndex(2), rb = with.reducedIndex(8);
  EXPECT_NEAR(dk(ra, ra), k, 1e-9 * k);
  EXPECT_NEAR(dk(rb, rb), k, 1e-9 * k);
  EXPECT_NEAR(dk(ra, rb), -k, 1e-9 * k);
  EXPECT_NEAR(dk(rb, ra), -k, 1e-9 * k);
  // Nothing else changes: the other entries are summed from the same element triplets in the
  // same order, so they are bit-identical; 1e-4 N/m (50 ulps of the 1.2e10 entries) is slack.
  Eigen::MatrixXd rest = dk;
  rest(ra, ra) = rest(rb, rb) = rest(ra, rb) = rest(rb, ra) = 0.0;
  EXPECT_LT(rest.cwiseAbs().maxCoeff(), 1e-4);
}

TEST(StructuralModel, RayleighCoefficientsGiveTheDampingRatioAtBothFrequencies) {
  const double zeta = 0.02, f1 = 4.78, f2 = 43.0;
  const auto [a, b] = rayleighCoefficients(zeta, f1, f2);
  auto ratio = [&, a = a, b = b](double f) {
    const double w = 2.0 * kPi * f;
    return a / (2.0 * w) + b * w / 2.0;
  };
  // Closed-form 2x2 solution: exact to rounding.
  EXPECT_NEAR(ratio(f1), zeta, 1e-12);
  EXPECT_NEAR(ratio(f2), zeta, 1e-12);
  // Below zeta strictly between the two frequencies, above it outside.
  EXPECT_LT(ratio(std::sqrt(f1 * f2)), zeta * 0.99);
  EXPECT_GT(ratio(0.5 * f1), zeta * 1.01);
  EXPECT_GT(ratio(2.0 * f2), zeta * 1.01);

  // In the model: C = a M + b K, and the modal damping ratio of modes 1 and 3 of a simply
  // supported beam is zeta when f1, f2 are those modes' frequencies.
  auto build = [&](double a_model, double b_model) {
    StructuralModel model;
    const int line = model.addLine("beam", 0.0, 25.0, 40, kSection);
    model.addSupport({line, 0.0}, SupportType::kPinned);
    model.addSupport({line, 25.0}, SupportType::kRoller);
    model.setRayleighDamping(a_model, b_model);
    model.assemble();
    return model;
  };
  const StructuralModel undamped = build(0.0, 0.0);
  const ModalResult modes = computeModes(undamped.stiffnessMatrix(), undamped.massMatrix(), {3});
  const auto [am, bm] =
      rayleighCoefficients(zeta, modes.frequencies_hz[0], modes.frequencies_hz[2]);
  const StructuralModel model = build(am, bm);
  const Eigen::MatrixXd c = dense(model.dampingMatrix());
  const Eigen::MatrixXd expect =
      am * dense(model.massMatrix()) + bm * dense(model.stiffnessMatrix());
  EXPECT_LT((c - expect).norm(), 1e-13 * expect.norm());
  for (int i : {0, 2}) {
    const Eigen::VectorXd phi = modes.shapes.col(i);  // mass-normalised
    const double w = 2.0 * kPi * modes.frequencies_hz[i];
    // phi^T C phi = 2 zeta omega for M-normalised modes; 1e-8 covers the eigen-solver's
    // residual (its vectors are M-orthonormal to ~1e-12).
    EXPECT_NEAR(phi.dot(c * phi) / (2.0 * w), zeta, 1e-8) << "mode " << i + 1;
  }
  EXPECT_THROW(rayleighCoefficients(zeta, 3.0, 3.0), std::invalid_argument);
}

TEST(StructuralModel, SupportOffANodeIsRejected) {
  StructuralModel model;
  const int line = model.addLine("beam", 0.0, 10.0, 4, kSection);
  EXPECT_THROW(model.addSupport({line, 1.0}, SupportType::kPinned), std::invalid_argument);
  EXPECT_NO_THROW(model.addSupport({line, 2.5}, SupportType::kPinned));
  EXPECT_THROW(model.addPointMass({{line, 11.0}, 10.0}), std::invalid_argument);
  EXPECT_THROW(model.addLine("beam", 0.0, 1.0, 1, kSection), std::invalid_argument);
}

TEST(StructuralModel, AccessorsBeforeAssemblyThrow) {
  StructuralModel model;
  const int line = model.addLine("beam", 0.0, 10.0, 4, kSection);
  model.addSupport({line, 0.0}, SupportType::kPinned);
  EXPECT_FALSE(model.isAssembled());
  EXPECT_THROW(model.massMatrix(), std::logic_error);
  EXPECT_THROW(model.dampingMatrix(), std::logic_error);
  EXPECT_THROW(model.stiffnessMatrix(), std::logic_error);
  EXPECT_THROW(model.numDofs(), std::logic_error);
  EXPECT_THROW(model.interpolate({line, 5.0}), std::logic_error);
  EXPECT_THROW(model.nodeVerticalDof({line, 5.0}), std::logic_error);
  EXPECT_THROW(model.reducedIndex(2), std::logic_error);
  try {
    model.stiffnessMatrix();
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("not assembled"), std::string::npos) << e.what();
  }
  // The description alone is readable before assembly.
  EXPECT_EQ(model.lines().size(), 1u);
  EXPECT_TRUE(model.contains({line, 5.0}));
  model.assemble();
  EXPECT_TRUE(model.isAssembled());
  EXPECT_EQ(model.numDofs(), 2 * 5 - 1);
}

TEST(StructuralModel, DescribingAfterAssemblyThrows) {
  StructuralModel model;
  const int line = model.addLine("beam", 0.0, 10.0, 4, kSection);
  model.assemble();
  EXPECT_THROW(model.addLine("slab", 0.0, 10.0, 4, kSection), std::logic_error);
  EXPECT_THROW(model.addSupport({line, 0.0}, SupportType::kPinned), std::logic_error);
  EXPECT_THROW(model.addSpringDashpot({{line, 1.0}, std::nullopt, 1e6, 0.0}), std::logic_error);
  EXPECT_THROW(model.addPointMass({{line, 1.0}, 10.0}), std::logic_error);
  EXPECT_THROW(model.setRayleighDamping(0.1, 0.0), std::logic_error);
  EXPECT_THROW(model.assemble(), std::logic_error);
  EXPECT_EQ(model.numDofs(), 10);  // unchanged
}

TEST(InterpolationRow, ScatterAddsScaledWeightsAtTheFreeDofsOnly) {
  InterpolationRow r;
  r.dof = {{3, -1, 0, 2, -1, -1, -1, -1}};
  r.weight.head<4>() << 0.5, 7.0, -0.25, 2.0;
  Eigen::VectorXd v(5);
  v << 1.0, 1.0, 1.0, 1.0, 1.0;
  r.scatterAdd(4.0, v);
  // By hand: v[3] += 0.5 * 4, v[0] += -0.25 * 4, v[2] += 2 * 4; the constrained weight 7 is
  // dropped and v[1], v[4] stay.
  Eigen::VectorXd expect(5);
  expect << 0.0, 1.0, 9.0, 3.0, 1.0;
  EXPECT_EQ(v, expect);
  r.scatterAdd(1.0, v, -2.0);  // v += -2 N^T
  expect << 0.5, 1.0, 5.0, 2.0, 1.0;
  EXPECT_EQ(v, expect);
  // The scatter is the transpose of dot(): u . (N^T x) = x (N u).
  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(5, 1.0, 3.0);
  Eigen::VectorXd nt = Eigen::VectorXd::Zero(5);
  r.scatterAdd(3.0, nt);
  EXPECT_DOUBLE_EQ(u.dot(nt), 3.0 * r.dot(u));
}

}  // namespace
}  // namespace vbi
