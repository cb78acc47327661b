// HistoryLoad, the fused step right-hand side: the same bits as Eigen's three products, for
// matrices that are not exactly symmetric (an assembled structure's are not, to the last bit).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "vbi_monitor/core/fem/history_load.h"

namespace vbi {
namespace {

Eigen::SparseMatrix<double> randomBanded(int n, int band, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - band); j <= std::min(n - 1, i + band); ++j)
      if ((i + 3 * j) % 4 != 1) t.emplace_back(i, j, u(rng) * 1e3);  // a ragged pattern
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

TEST(HistoryLoad, SameBitsAsEigensThreeProducts) {
  const int n = 300;
  const auto m = randomBanded(n, 3, 1), c = randomBanded(n, 5, 2), k = randomBanded(n, 2, 3);
  const Eigen::VectorXd hm = Eigen::VectorXd::Random(n), hc = Eigen::VectorXd::Random(n),
                        hk = Eigen::VectorXd::Random(n);
  const HistoryLoad load(m, c, k);
  Eigen::VectorXd expected(n), r;
  expected.noalias() = m * hm;
  expected.noalias() += c * hc;
  load.evaluate(hm, hc, hk, false, r);
  EXPECT_TRUE(sameBits(r, expected)) << "Newmark form, max diff "
                                     << (r - expected).cwiseAbs().maxCoeff();
  expected.noalias() += k * hk;
  load.evaluate(hm, hc, hk, true, r);
  EXPECT_TRUE(sameBits(r, expected)) << "HHT form, max diff "
                                     << (r - expected).cwiseAbs().maxCoeff();
  // And the sum itself is right (a gather over the wrong rows would give other numbers).
  const Eigen::VectorXd dense =
      Eigen::MatrixXd(m) * hm + Eigen::MatrixXd(c) * hc + Eigen::MatrixXd(k) * hk;
  EXPECT_LT((r - dense).cwiseAbs().maxCoeff(), 1e-9 * dense.cwiseAbs().maxCoeff());
}

TEST(HistoryLoad, RefusesMatricesOfDifferentSizes) {
  const auto a = randomBanded(10, 1, 1), b = randomBanded(11, 1, 2);
  EXPECT_THROW(HistoryLoad(a, a, b), std::invalid_argument);
}

}  // namespace
}  // namespace vbi
