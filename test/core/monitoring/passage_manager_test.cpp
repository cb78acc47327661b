#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "vbi_monitor/core/monitoring/passage_manager.h"

namespace vbi {
namespace {

struct Bridge {
  StructuralModel model;
  std::unique_ptr<VbiSimulation> sim;
  Bridge() {
    const int l = model.addLine("beam", 0.0, 25.0, 50, {2.87e9, 2.9, 2303.0});
    model.addSupport({l, 0.0}, SupportType::kPinned);
    model.addSupport({l, 25.0}, SupportType::kPinned);
    model.assemble();
    sim = std::make_unique<VbiSimulation>(model, l, TimeIntegrator::hhtAlpha(1e-3),
                                          CouplingSolver::kFactorOnce, 9.81);
  }
};

PassageRequest sprungMass(std::uint32_t id, double entry) {
  PassageRequest r;
  r.id = id;
  r.train_id = "sm";
  r.speed = 25.0;
  r.entry_time = entry;
  VehicleSpec v;
  v.type = VehicleType::kSprungMass;
  v.body_mass = 5750;
  v.suspension_stiffness = VehicleModel::kRigid;
  r.vehicles = {v};
  return r;
}

TEST(PassageManager, TrainEntersAndLeavesAtTheScheduledTimes) {
  Bridge b;
  PassageManager pm(*b.sim, {0.0, 25.0, 1.0, 0.5});
  EXPECT_EQ(pm.submit(sprungMass(1, 0.2)).type, PassageEventType::kScheduled);
  std::vector<PassageEventRecord> ev;
  while (b.sim->time() < 2.0) {
    pm.beforeStep(ev);
    b.sim->step();
    pm.afterStep(ev);
  }
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[0].type, PassageEventType::kEntered);
  EXPECT_NEAR(ev[0].time, 0.2, 1e-3 + 1e-12);  // within one step of the entry time
  EXPECT_EQ(ev[1].type, PassageEventType::kLeft);
  EXPECT_NEAR(ev[1].time, 0.2 + 25.0 / 25.0, 1e-3 + 1e-12);
  EXPECT_EQ(ev[2].type, PassageEventType::kFreeDecayEnded);
  EXPECT_NEAR(ev[2].time, 1.2 + 0.5, 1e-3 + 1e-12);
  EXPECT_FALSE(pm.busy());
  EXPECT_TRUE(b.sim->vehicles().empty());
}

TEST(PassageManager, OpenPassagesListWaitingAndRunningTrainsUntilTheirFreeDecayEnds) {
  Bridge b;
  PassageManager pm(*b.sim, {0.0, 25.0, 1.0, 0.5});
  pm.submit(sprungMass(7, 0.2));
  pm.submit(sprungMass(8, 5.0));
  std::vector<PassageEventRecord> ev;
  auto runTo = [&](double t) {
    while (b.sim->time() < t) {
      pm.beforeStep(ev);
      b.sim->step();
      pm.afterStep(ev);
    }
  };
  ASSERT_EQ(pm.openPassages().size(), 2u);
  runTo(1.5);  // 7 has left, in its free decay; 8 waits
  auto open = pm.openPassages();
  ASSERT_EQ(open.size(), 2u);
  EXPECT_EQ(open[0].id, 7u);
  EXPECT_EQ(open[1].id, 8u);
  runTo(2.0);  // 7's free decay has ended
  open = pm.openPassages();
  ASSERT_EQ(open.size(), 1u);
  EXPECT_EQ(open[0].id, 8u);
  EXPECT_EQ(open[0].train_id, "sm");
}

TEST(PassageManager, TwoTrainsCanBeOnTheBridgeAtOnce) {
  Bridge b;
  PassageManager pm(*b.sim, {0.0, 25.0, 1.0, 0.1});
  pm.submit(sprungMass(1, 0.1));
  pm.submit(sprungMass(2, 0.5));
  std::vector<PassageEventRecord> ev;
  size_t max_vehicles = 0;
  while (b.sim->time() < 2.5) {
    pm.beforeStep(ev);
    b.sim->step();
    pm.afterStep(ev);
    max_vehicles = std::max(max_vehicles, b.sim->vehicles().size());
  }
  EXPECT_EQ(max_vehicles, 2u);
  EXPECT_EQ(ev.size(), 6u);
}

TEST(PassageManager, BadOrLateRequestsAreRefusedWithAReason) {
  Bridge b;
  PassageManager pm(*b.sim, {0.0, 25.0, 1.0, 0.1});
  PassageRequest r = sprungMass(1, 1.0);
  r.speed = std::nan("");
  auto e = pm.submit(r);
  EXPECT_EQ(e.type, PassageEventType::kRefused);
  EXPECT_NE(e.detail.find("speed"), std::string::npos);
  r = sprungMass(2, 1.0);
  r.vehicles[0].body_mass = -1.0;
  e = pm.submit(r);
  EXPECT_EQ(e.type, PassageEventType::kRefused);
  EXPECT_NE(e.detail.find("vehicle 0 (sprung_mass)"), std::string::npos) << e.detail;
  EXPECT_EQ(pm.submit(sprungMass(3, 1.0)).type, PassageEventType::kScheduled);
  e = pm.submit(sprungMass(3, 2.0));
  EXPECT_EQ(e.type, PassageEventType::kRefused);
  EXPECT_NE(e.detail.find("already received"), std::string::npos);
  for (int i = 0; i < 100; ++i) b.sim->step();
  e = pm.submit(sprungMass(4, 0.05));
  EXPECT_EQ(e.type, PassageEventType::kRefused);
  EXPECT_NE(e.detail.find("too late"), std::string::npos);
  r = sprungMass(5, 1.0);
  r.vehicles.clear();
  EXPECT_EQ(pm.submit(r).type, PassageEventType::kRefused);
}

}  // namespace
}  // namespace vbi
