// Stepping the 3D bridge (model: 3d): the wheelset on a track's two rails, the full model against
// a static solve under a crawling vehicle, and the reduced model (solid_bridge.reduction, modal)
// against the full one at A2 with the cut-off chosen by a convergence study. A coarse single
// 12 m span keeps each run to a few thousand DOFs and a few hundred steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "vbi_monitor/core/fem/sparse_cholesky.h"
#include "vbi_monitor/core/io/config_error.h"
#include "vbi_monitor/core/io/scenario_loader.h"
#include "vbi_monitor/core/monitoring/live_simulation.h"
#include "vbi_monitor/core/monitoring/scenario_runner.h"

namespace vbi {
namespace {

/// A 12 m box girder (15 Hz first vertical bending), one track; rails on 25 m approaches so the
/// wheel stays on them through the free decay. `extra` is appended to the solid_bridge section,
/// `track_y` is the track's centre line.
std::string smallBridge(const std::string& extra = "", double track_y = 0.0,
                        double speed = 20.0, double first_axle_x = -1.0) {
  return "name: small_3d\n"
         "model: 3d\n"
         "time: {dt: 0.002, duration: auto, free_decay: 0.6}\n"
         "integrator: {type: hht_alpha, alpha: -0.05}\n"
         "structure:\n"
         "  lines:\n"
         "    - {name: rail, x_start: -30.0, length: 80.0, element_length: 0.5, E: 2.0e11,"
         " I: 6.434e-5, density: 7850, area: 0.01528}\n"
         "  springs:\n"
         "    - {line: rail, x: -30.0, x_end: 50.0, spacing: 0.5, stiffness: 7.0e7}\n"
         "track: {rail_line: rail}\n"
         "train:\n"
         "  speed: " + std::to_string(speed) + "\n"
         "  first_axle_x: " + std::to_string(first_axle_x) + "\n"
         "  vehicles:\n"
         "    - {type: sprung_mass, body_mass: 20000, wheel_mass: 1500,"
         " suspension_stiffness: 2.0e6, suspension_damping: 2.0e4}\n"
         "sensors:\n"
         "  - {name: A2, line: rail, x: 6.0}\n"
         "  - {name: A2_lateral, line: rail, x: 6.0, direction: lateral}\n"
         "solid_bridge:\n"
         "  spans: [12.0]\n"
         "  tracks: [" + std::to_string(track_y) + "]\n"
         "  element_size: 1.5\n"
         "  girder: {depth: 1.5, top_width: 6.0, bottom_width: 3.0, top_slab_thickness: 0.3,"
         " bottom_slab_thickness: 0.3, web_thickness: 0.4, diaphragm_length: 0.5}\n"
         "  rails: {approach_length: 25.0}\n"
         "  bearings: {width: 0.4, length: 0.4}\n"
         "  rayleigh_damping: {zeta: 0.02, f1: 5.0, f2: 40.0}\n" +
         extra;
}

Scenario scenarioOf(const std::string& text) { return parseScenario(text, "small_3d.yaml"); }

TEST(SolidStepping, AWheelsetRowIsTheMeanOfTheTwoRailsRows) {
  const SolidBridgeModel model = scenarioOf(smallBridge()).buildSolidModel();
  ASSERT_EQ(model.numTracks(), 1);
  const std::vector<int> lines = model.trackLines(0);
  ASSERT_EQ(lines.size(), 2u);
  const double x = 5.3;
  const InterpolationRow row = model.trackRow(0, x);
  const InterpolationRow left = model.interpolate({lines[0], x});
  const InterpolationRow right = model.interpolate({lines[1], x});
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(row.dof[k], left.dof[k]);
    EXPECT_EQ(row.dof[4 + k], right.dof[k]);
    EXPECT_DOUBLE_EQ(row.weight[k], 0.5 * left.weight[k]);
    EXPECT_DOUBLE_EQ(row.weight[4 + k], 0.5 * right.weight[k]);
  }
  EXPECT_TRUE(model.trackContains(0, x));
  EXPECT_FALSE(model.trackContains(0, 1000.0));
  EXPECT_THROW(model.trackLines(1), std::out_of_range);
}

TEST(SolidStepping, AWheelsetOnASymmetricTrackLoadsBothRailsEqually) {
  ScenarioRunner r(scenarioOf(smallBridge("", 0.0, 20.0, 5.0)));
  const VbiSimulation& sim = r.simulation();
  ASSERT_FALSE(sim.isPlanar());
  EXPECT_THROW(sim.model(), std::logic_error);
  ASSERT_EQ(sim.trackLines().size(), 2u);
  const double x = sim.vehicles()[0].wheelPosition(0, sim.time());
  const double wl = sim.bridge().interpolate({sim.trackLines()[0], x}).dot(sim.displacement());
  const double wr = sim.bridge().interpolate({sim.trackLines()[1], x}).dot(sim.displacement());
  // Static start: the rails deflect under the wheelset by the same amount (a symmetric track on
  // a symmetric girder), about a millimetre.
  EXPECT_LT(wl, -1e-4);
  EXPECT_NEAR(wl / wr, 1.0, 1e-6);
  const double weight = 21500.0 * r.scenario().gravity;
  EXPECT_NEAR(sim.vehicles()[0].contact_force[0], weight, 1e-6 * weight);
}

TEST(SolidStepping, AnEccentricTrackTwistsTheGirder) {
  // The track 1 m left of the axle: the deck's centre node moves laterally (torsion), which a
  // lateral sensor reads; on the centred track it does not.
  auto peak_lateral = [](double y) {
    Scenario s = scenarioOf(smallBridge("", y, 20.0, 5.0));
    s.duration = 0.1;
    ScenarioRunner r(std::move(s));
    return std::abs(r.run(nullptr).sensors[1].displacement.value);
  };
  const double centred = peak_lateral(0.0), eccentric = peak_lateral(1.0);
  EXPECT_GT(eccentric, 1e-7);
  EXPECT_LT(centred, 1e-6 * eccentric);
}

TEST(SolidStepping, ACrawlingVehicleDeflectsTheFullModelAsTheStaticSolve) {
  // 0.5 m/s (the first mode's period is 0.07 s): the response is quasi-static, so after 0.5 m
  // the bridge is the static solution K d = -W N^T under the wheelset where it now is.
  Scenario s = scenarioOf(smallBridge("", 0.0, 0.5, 5.5));
  s.dt = 5e-3;
  ScenarioRunner r(std::move(s));
  VbiSimulation& sim = r.simulation();
  for (int i = 0; i < 200; ++i) sim.step();
  const double x = sim.vehicles()[0].wheelPosition(0, sim.time());
  ASSERT_NEAR(x, 6.0, 1e-9);
  const RailBridgeModel& b = sim.bridge();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(b.numDofs());
  b.trackRow(sim.track(), x).scatterAdd(-sim.vehicles()[0].contact_force[0], f);
  SparseCholesky k;
  k.compute(b.stiffnessMatrix());
  const Eigen::VectorXd d = k.solve(f);
  const InterpolationRow& a2 = r.sensors()[0].row();
  const double stepped = sim.readPoint(a2).displacement;
  ASSERT_TRUE(d.allFinite());
  EXPECT_NEAR(stepped / a2.dot(d), 1.0, 0.01);
  EXPECT_NEAR((sim.displacement() - d).norm() / d.norm(), 0.0, 0.02);
  EXPECT_NEAR(sim.vehicles()[0].contact_force[0], 21500.0 * r.scenario().gravity,
              0.01 * 21500.0 * r.scenario().gravity);
}

std::string modal(double cutoff_hz, int patterns_per_span = 0) {
  std::string r = "  reduction: {method: modal, cutoff_hz: " + std::to_string(cutoff_hz);
  if (patterns_per_span > 0) {
    r += ", static_correction: {patterns_per_span: " + std::to_string(patterns_per_span) + "}";
  }
  return r + "}\n";
}

TEST(SolidStepping, TheStaticCorrectionGivesTheStaticDeflectionAtALowCutoff) {
  // The wheelset's weight at midspan, solved statically: the full model against (b) at 60 Hz
  // (9 modes held at the rails), with and without the static correction. Without it the girder
  // follows the rails only through modes far above the cut-off, so it deflects too little.
  const SolidBridgeModel model = scenarioOf(smallBridge()).buildSolidModel();
  const double weight = 21500.0 * 9.81;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.numDofs());
  model.trackRow(0, 6.0).scatterAdd(-weight, f);
  SparseCholesky k;
  k.compute(model.stiffnessMatrix());
  const InterpolationRow a2 = model.nodeRow(model.mesh().nearestDeckNode(6.0, 0.0), Axis::kZ);
  const double full = a2.dot(k.solve(f));
  ASSERT_LT(full, -1e-4);
  auto reduced = [&](int patterns_per_span) {
    const CraigBamptonReduction r =
        scenarioOf(smallBridge(modal(60.0, patterns_per_span))).buildSolidReduction(model);
    EXPECT_EQ(r.numCorrectionVectors(), 2 * patterns_per_span);  // two rails, one girder
    SparseCholesky kr;
    kr.compute(r.stiffnessMatrix());
    return r.recover(a2, kr.solve(Eigen::VectorXd(r.transformation().transpose() * f)));
  };
  const double plain = reduced(0), corrected = reduced(6);
  std::printf("static deflection at A2: full %.4e m, 60 Hz %+.2f %%, with 6 patterns a rail "
              "%+.2f %%\n", full, 100.0 * (plain / full - 1.0), 100.0 * (corrected / full - 1.0));
  EXPECT_NEAR(corrected / full, 1.0, 0.01);
  EXPECT_GT(std::abs(plain / full - 1.0), 0.05);
}

struct Record {
  std::vector<double> t, v, d;  // A2 velocity (m/s) and displacement (m)
  double left_at = 0.0;         // s: the wheel off the bridge
  int stepped = 0;              // size of the stepped state
};

Record run(const std::string& text) {
  ScenarioRunner r(scenarioOf(text));
  Record rec;
  rec.stepped = r.simulation().stateSize();
  rec.left_at = r.scenario().autoDuration(*r.solidModel());
  r.run([&](const std::vector<double>& row) {
    rec.t.push_back(row[0]);
    rec.d.push_back(row[1]);  // A2.displacement
    rec.v.push_back(row[2]);  // A2.velocity
  });
  return rec;
}

double peakDuringPassage(const std::vector<double>& x, const Record& r) {
  double p = 0.0;
  for (size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] <= r.left_at) p = std::max(p, std::abs(x[i]));
  return p;
}

/// Mean frequency (Hz) of the A2 velocity's zero crossings after the wheel has left (linear
/// interpolation between samples).
double freeDecayHz(const Record& r) {
  std::vector<double> crossings;
  for (size_t i = 1; i < r.t.size(); ++i) {
    if (r.t[i - 1] < r.left_at + 0.05) continue;
    const double a = r.v[i - 1], b = r.v[i];
    if ((a < 0.0) != (b < 0.0)) {
      crossings.push_back(r.t[i - 1] + (r.t[i] - r.t[i - 1]) * a / (a - b));
    }
  }
  if (crossings.size() < 3) return 0.0;
  return 0.5 * static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
}

const Record& fullRecord() {
  static const Record r = run(smallBridge());
  return r;
}

TEST(SolidStepping, TheReducedModelConvergesToTheFullOneAsTheCutoffRises) {
  // The rails physical, the rest in its modes with the rails held plus the static correction of
  // 8 patterns a rail (16 vectors). The correction vectors' Ritz frequencies lie above the
  // cut-off, so a cut-off too close to the wheel's fastener-passing frequency (20 m/s over
  // 0.625 m: 32 Hz) lets them ring; the chosen cut-off is the first with the three agreement
  // figures under 2 %, and they stay so above it. Without the correction, that cut-off misses.
  const Record& full = fullRecord();
  const double d_full = peakDuringPassage(full.d, full);
  const double v_full = peakDuringPassage(full.v, full);
  const double f_full = freeDecayHz(full);
  EXPECT_NEAR(f_full, 15.0, 2.0);  // the girder's first vertical bending, with the track
  struct Errors {
    double d, v, f;
    double worst() const { return std::max(d, std::max(v, f)); }
  };
  auto errors = [&](const std::string& reduction, double c) {
    const Record red = run(smallBridge(reduction));
    EXPECT_LT(red.stepped, full.stepped / 3);
    const Errors e{std::abs(peakDuringPassage(red.d, red) / d_full - 1.0),
                   std::abs(peakDuringPassage(red.v, red) / v_full - 1.0),
                   std::abs(freeDecayHz(red) / f_full - 1.0)};
    std::printf("%s cut-off %3.0f Hz: %d DOFs stepped (full %d); A2 peak displacement %+.2f %%, "
                "peak velocity %+.2f %%, free-decay frequency %+.2f %% (full %.3f Hz)\n",
                reduction.find("static_correction") != std::string::npos ? "corrected" : "modal",
                c, red.stepped, full.stepped, 100.0 * e.d, 100.0 * e.v, 100.0 * e.f, f_full);
    return e;
  };
  const std::vector<double> cutoffs{30.0, 45.0, 60.0, 90.0};
  std::vector<Errors> e;
  double chosen = 0.0;
  for (double c : cutoffs) {
    e.push_back(errors(modal(c, 8), c));
    if (chosen == 0.0 && e.back().worst() < 0.02) chosen = c;
  }
  EXPECT_GT(e.front().worst(), 0.02);  // the lowest cut-off is too low: the study means something
  EXPECT_EQ(chosen, 45.0);
  for (size_t i = 1; i < cutoffs.size(); ++i) EXPECT_LT(e[i].worst(), 0.02) << cutoffs[i];
  const Errors plain = errors(modal(chosen), chosen);
  EXPECT_GT(plain.d, 0.05);
  EXPECT_GT(plain.v, 0.05);
}

TEST(SolidStepping, TheReducedModelAtTheChosenCutoffAgreesWithinTwoPercentAtA2) {
  const Record& full = fullRecord();
  const Record red = run(smallBridge(modal(45.0, 8)));
  EXPECT_NEAR(peakDuringPassage(red.v, red) / peakDuringPassage(full.v, full), 1.0, 0.02);
  EXPECT_NEAR(peakDuringPassage(red.d, red) / peakDuringPassage(full.d, full), 1.0, 0.02);
  EXPECT_NEAR(freeDecayHz(red) / freeDecayHz(full), 1.0, 0.02);
}

TEST(SolidStepping, TheLiveSimulationRunsThe3DModel) {
  // What the simulator node runs with ~model 3d: the scenario's train enters and leaves the 3D
  // bridge, and the modes it publishes are the 3D model's, named as such.
  LiveSimulationOptions o;
  o.sensor_rate = 100.0;  // every 5th step
  o.play_scenario_train = true;
  o.free_decay = 0.1;
  LiveSimulation live(scenarioOf(smallBridge()), o);
  EXPECT_EQ(live.numDofs(), live.simulation().bridge().numDofs());
  EXPECT_DOUBLE_EQ(live.bridgeEnd(), 12.0);
  std::vector<PassageEventRecord> events;
  bool left = false;
  while (live.time() < 1.5 && !left) {
    live.advance(events);
    for (const auto& e : events) left = left || e.type == PassageEventType::kLeft;
  }
  EXPECT_TRUE(left);
  EXPECT_TRUE(live.readSensors()[0].finite);
  const SensorModes m = live.sensorModes();
  ASSERT_FALSE(m.descriptions.empty());
  EXPECT_NE(m.descriptions[0].find("vertical bending of span 1"), std::string::npos)
      << m.descriptions[0];
}

TEST(SolidStepping, ScenarioKeysAreCheckedAndNamed) {
  auto message = [](const std::string& text) {
    try {
      parseScenario(text, "small_3d.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // 3d without a solid_bridge section.
  std::string no_solid = smallBridge();
  no_solid = no_solid.substr(0, no_solid.find("solid_bridge:"));
  EXPECT_NE(message(no_solid).find("model"), std::string::npos) << message(no_solid);
  std::string bad_model = smallBridge();
  bad_model.replace(bad_model.find("model: 3d"), 9, "model: 4d");
  EXPECT_NE(message(bad_model).find("'4d'"), std::string::npos) << message(bad_model);
  EXPECT_NE(message(smallBridge("  train_track: 2\n")).find("train_track"), std::string::npos);
  EXPECT_NE(message(smallBridge(modal(-1.0))).find("cutoff_hz"), std::string::npos);
  // The static correction: a count in range, for the modal reduction only.
  const std::string zero = message(smallBridge(
      "  reduction: {method: modal, cutoff_hz: 60, static_correction: {patterns_per_span: 0}}\n"));
  EXPECT_NE(zero.find("patterns_per_span"), std::string::npos) << zero;
  const std::string cb = message(smallBridge("  reduction: {method: craig_bampton, cutoff_hz: 60, "
                                             "static_correction: {patterns_per_span: 4}}\n"));
  EXPECT_NE(cb.find("static_correction"), std::string::npos) << cb;
  EXPECT_NE(cb.find("modal only"), std::string::npos) << cb;
  EXPECT_EQ(message(smallBridge(modal(60.0, 4))), "");
  // A lateral sensor needs the 3D model.
  std::string lateral_2d = smallBridge();
  lateral_2d.replace(lateral_2d.find("model: 3d"), 9, "model: 2d");
  EXPECT_NE(message(lateral_2d).find("sensors[1].direction"), std::string::npos)
      << message(lateral_2d);
  EXPECT_EQ(message(smallBridge()), "");
  EXPECT_EQ(scenarioOf(smallBridge()).model, BridgeModelKind::k3d);
}

}  // namespace
}  // namespace vbi
