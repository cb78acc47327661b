// The paper's three-dimensional bridge (box_girder_mesh.h defaults: three 34.9 m box girders on
// bearings and piers, two tracks of two rails on spring-dashpots), meshed at several element
// sizes:
//   - assembly: meshing and assembling M, C, K (SolidBridgeModel);
//   - factor: CHOLMOD's analysis and factorisation of the effective matrix of an HHT-alpha
//     step at dt = 1 ms (cM M + cC C + cK K), what a factor-once run does once;
//   - eigen: the 12 lowest modes (Spectra shift-invert on the CHOLMOD factor of K - sigma M).
// Counters: dofs, nnz_K (and f1_hz for the eigen-analysis). After the runs, the growth of each
// time with the DOFs is fitted as t = c dofs^p by least squares on the logarithms and printed,
// for the CPU time (the process's: the work is single-threaded; on a busy machine the wall time
// also counts the waits for a core) and the wall time.
// Large meshes (up to about 1e5 DOFs) are here only, never in the tests.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "vbi_monitor/core/fem/eigen_analysis.h"
#include "vbi_monitor/core/fem/solid_bridge_model.h"
#include "vbi_monitor/core/fem/sparse_cholesky.h"
#include "vbi_monitor/core/fem/time_integrator.h"

namespace {

using clock_type = std::chrono::steady_clock;

/// CPU time of the process, s.
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Wall and CPU seconds of the code between start() and stop(), summed over the iterations.
struct Stopwatch {
  clock_type::time_point wall0;
  double cpu0 = 0.0, wall = 0.0, cpu = 0.0;
  void start() {
    wall0 = clock_type::now();
    cpu0 = cpuSeconds();
  }
  void stop() {
    cpu += cpuSeconds() - cpu0;
    wall += std::chrono::duration<double>(clock_type::now() - wall0).count();
  }
};
constexpr double kDt = 1e-3;  // s, the case study's

/// Which bridge: the paper's, or its first girder alone (one span on its bearings, no track),
/// whose coarse meshes reach down to 1e3 DOFs (the paper's has 7 500 DOFs of rail at any size).
enum Bridge : int { kPaper = 0, kOneGirder = 1 };
const char* const kBridgeName[] = {"paper bridge", "one girder"};

/// The bridge at element size h (m), with room for the finest mesh.
vbi::BoxGirderBridge bridge(Bridge which, double h) {
  vbi::BoxGirderBridge b;
  if (which == kOneGirder) {
    b.spans = {34.9};
    b.tracks = {};
  }
  b.element_size = h;
  b.max_dofs = 150000;
  return b;
}

/// Each mesh assembled once per process (the factor and eigen benchmarks share it).
const vbi::SolidBridgeModel& model(Bridge which, double h) {
  static std::map<std::pair<int, double>, std::unique_ptr<vbi::SolidBridgeModel>> cache;
  auto& m = cache[{which, h}];
  if (!m) m = std::make_unique<vbi::SolidBridgeModel>(vbi::meshBoxGirderBridge(bridge(which, h)));
  return *m;
}

/// One run: DOFs, CPU and wall seconds per iteration.
struct Sample {
  double dofs, cpu, wall;
};
/// The runs by what was timed, for the growth fit printed at the end.
std::map<std::string, std::vector<Sample>>& samples() {
  static std::map<std::string, std::vector<Sample>> s;
  return s;
}

double elementSize(const benchmark::State& state) { return state.range(0) / 1000.0; }
Bridge which(const benchmark::State& state) { return static_cast<Bridge>(state.range(1)); }

void record(benchmark::State& state, const std::string& what, int dofs, const Stopwatch& w) {
  const double n = static_cast<double>(state.iterations());
  samples()[std::string(kBridgeName[which(state)]) + ", " + what].push_back(
      {static_cast<double>(dofs), w.cpu / n, w.wall / n});
  state.counters["dofs"] = dofs;
  state.counters["element_size_m"] = elementSize(state);
}

void BM_Assemble(benchmark::State& state) {
  const vbi::BoxGirderBridge b = bridge(which(state), elementSize(state));
  int dofs = 0;
  long nnz = 0, solids = 0;
  Stopwatch w;
  for (auto _ : state) {
    w.start();
    const vbi::SolidBridgeModel m(vbi::meshBoxGirderBridge(b));
    w.stop();
    dofs = m.numDofs();
    nnz = static_cast<long>(m.stiffnessMatrix().nonZeros());
    solids = m.mesh().numElements();
  }
  record(state, "assembly", dofs, w);
  state.counters["nnz_K"] = static_cast<double>(nnz);
  state.counters["solids"] = static_cast<double>(solids);
}

void BM_Factor(benchmark::State& state) {
  const vbi::SolidBridgeModel& m = model(which(state), elementSize(state));
  const vbi::TimeIntegrator ti = vbi::TimeIntegrator::hhtAlpha(kDt);
  const Eigen::SparseMatrix<double> k_hat = ti.massCoefficient() * m.massMatrix() +
                                            ti.dampingCoefficient() * m.dampingMatrix() +
                                            ti.stiffnessCoefficient() * m.stiffnessMatrix();
  Stopwatch w;
  for (auto _ : state) {
    w.start();
    vbi::SparseCholesky c;
    c.compute(k_hat);
    w.stop();
    benchmark::DoNotOptimize(c.rows());
  }
  record(state, "factor", m.numDofs(), w);
  state.counters["nnz_K"] = static_cast<double>(m.stiffnessMatrix().nonZeros());
}

void BM_Eigen(benchmark::State& state) {
  const vbi::SolidBridgeModel& m = model(which(state), elementSize(state));
  vbi::EigenAnalysisOptions o;
  o.num_modes = 12;
  double f1 = 0.0;
  Stopwatch w;
  for (auto _ : state) {
    w.start();
    const vbi::ModalResult r = vbi::computeModes(m.stiffnessMatrix(), m.massMatrix(), o);
    w.stop();
    f1 = r.frequencies_hz[0];
  }
  record(state, "eigen (12 modes)", m.numDofs(), w);
  state.counters["f1_hz"] = f1;
}

/// p of the least-squares fit log t = log c + p log n.
double growthExponent(const std::vector<Sample>& s, double Sample::*time) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const Sample& r : s) {
    const double x = std::log(r.dofs), y = std::log(r.*time);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double k = static_cast<double>(s.size());
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

void printGrowth() {
  for (const auto& [what, s] : samples()) {
    if (s.size() < 2) continue;
    double lo = s[0].dofs, hi = s[0].dofs;
    for (const Sample& r : s) lo = std::min(lo, r.dofs), hi = std::max(hi, r.dofs);
    std::printf("growth  %-30s t ~ dofs^%.2f CPU, ^%.2f wall  (%zu meshes, %.0f to %.0f DOFs)\n",
                what.c_str(), growthExponent(s, &Sample::cpu), growthExponent(s, &Sample::wall),
                s.size(), lo, hi);
  }
}

// {element size in mm, Bridge}: 1.5 m is the paper's bridge (37 110 DOFs).
void sizes(benchmark::internal::Benchmark* b) {
  for (int h : {6000, 3000, 1500, 1000, 700, 600}) b->Args({h, kPaper});
  for (int h : {12000, 6000, 3000, 1500, 1000, 700, 500, 350}) b->Args({h, kOneGirder});
}

}  // namespace

BENCHMARK(BM_Assemble)->Apply(sizes)->UseRealTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Factor)->Apply(sizes)->UseRealTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Eigen)->Apply(sizes)->UseRealTime()->Iterations(1)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printGrowth();
  return 0;
}
