// HistoryLoad, the step right-hand side from the state's products with M, C, K: the sums of
// Eigen's three products of the history vectors, right after a reset and after many steps in
// which the rates' products are only updated.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "vbi_monitor/core/fem/history_load.h"
#include "vbi_monitor/core/fem/time_integrator.h"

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

/// M h_m + C h_c + K h_k from the history vectors of the state, by Eigen's products.
Eigen::VectorXd direct(const TimeIntegrator& ti, const Eigen::SparseMatrix<double>& m,
                       const Eigen::SparseMatrix<double>& c, const Eigen::SparseMatrix<double>& k,
                       const Eigen::VectorXd& d, const Eigen::VectorXd& v,
                       const Eigen::VectorXd& a) {
  Eigen::VectorXd hm, hc, hk;
  ti.history(d, v, a, hm, hc, hk);
  return m * hm + c * hc + k * hk;
}

double relativeError(const Eigen::VectorXd& r, const Eigen::VectorXd& expected) {
  return (r - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
}

TEST(HistoryLoad, GivesEigensThreeProductsOfTheHistoryVectors) {
  const int n = 300;
  // Different ragged patterns, so the merged pattern has entries that one matrix lacks.
  const auto m = randomBanded(n, 3, 1), c = randomBanded(n, 5, 2), k = randomBanded(n, 2, 3);
  const Eigen::VectorXd d = Eigen::VectorXd::Random(n), v = Eigen::VectorXd::Random(n),
                        a = Eigen::VectorXd::Random(n);
  HistoryLoad load(m, c, k);
  Eigen::VectorXd r;
  for (const TimeIntegrator& ti : {TimeIntegrator::newmark(1e-3), TimeIntegrator::hhtAlpha(1e-3)}) {
    load.reset(d, v, a);
    load.evaluate(ti, r);
    EXPECT_LT(relativeError(r, direct(ti, m, c, k, d, v, a)), 1e-14) << ti.describe();
  }
}

TEST(HistoryLoad, UpdatedProductsFollowTheStateOverManySteps) {
  // A random displacement history; v and a by the integrator's updates, as a step makes them.
  // The load from the updated products stays the load of the state, to rounding, over more
  // steps than the refresh interval, and under Newmark average acceleration (whose rate updates
  // are only marginally stable) as under HHT-alpha.
  const int n = 200;
  const auto m = randomBanded(n, 3, 4), c = randomBanded(n, 3, 5), k = randomBanded(n, 3, 6);
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  for (const TimeIntegrator& ti : {TimeIntegrator::newmark(1e-3), TimeIntegrator::hhtAlpha(1e-3)}) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n), v = d, a = d, d1(n), r;
    HistoryLoad load(m, c, k);
    load.reset(d, v, a);
    double worst = 0.0;
    for (long step = 0; step < 3 * HistoryLoad::kRefreshSteps / 2; ++step) {
      for (int i = 0; i < n; ++i) d1[i] = d[i] + 1e-4 * g(rng) + 1e-6 * std::sin(0.01 * step + i);
      ti.update(d1, d, v, a);
      d.swap(d1);
      load.advance(d, v, a, ti);
      load.evaluate(ti, r);
      worst = std::max(worst, relativeError(r, direct(ti, m, c, k, d, v, a)));
    }
    EXPECT_LT(worst, 1e-9) << ti.describe();
    EXPECT_GT(worst, 0.0) << "updated, not recomputed: rounding must show";
    std::printf("[measured] %s: updated products' load within %.1e of the state's\n",
                ti.describe().c_str(), worst);
  }
}

TEST(HistoryLoad, RefusesMatricesOfDifferentSizes) {
  const auto a = randomBanded(10, 1, 1), b = randomBanded(11, 1, 2);
  EXPECT_THROW(HistoryLoad(a, a, b), std::invalid_argument);
}

}  // namespace
}  // namespace vbi
