// core/env/RULES.md section 3 (inventories) and phase 5: consumption with waiting patients,
// restock tasks (threshold, urgency, one open per clinic, max_active), delivered units.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/env/env.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::kClinic0;
using envtest::kDepot0;
using envtest::kDepot1;
using envtest::kOpen;
using envtest::quiet_config;
using envtest::World;

EnvConfig consuming(double rho, int fleet = 1) {
  EnvConfig c = quiet_config(fleet);
  c.consumption = rho;
  return c;
}

int count_restocks(const Env& env, int clinic) {
  return static_cast<int>(
      std::count_if(env.active_tasks().begin(), env.active_tasks().end(),
                    [&](const Task& t) { return t.restock && t.target_clinic == clinic; }));
}

const Task* restock_of(const Env& env, int clinic) {
  for (const Task& t : env.active_tasks()) {
    if (t.restock && t.target_clinic == clinic) return &t;
  }
  return nullptr;
}

TEST(Inventory, StartsAtInventory0) {
  World w(consuming(0.1));
  EXPECT_DOUBLE_EQ(w.env.inventory(0), 10.0);
  EXPECT_DOUBLE_EQ(w.env.inventory(1), 10.0);
}

TEST(Inventory, ConsumptionWithoutPatientsIsRho) {
  World w(consuming(0.1));
  w.place(0, kOpen);
  w.step({kStay});
  EXPECT_NEAR(w.env.inventory(0), 9.9, 1e-12);
  EXPECT_NEAR(w.env.inventory(1), 9.9, 1e-12);
  w.step({kStay});
  EXPECT_NEAR(w.env.inventory(0), 9.8, 1e-12);
}

TEST(Inventory, ConsumptionGrowsWithWaitingPatients) {
  World w(consuming(0.1));
  w.place(0, kOpen);  // picks nothing up
  for (int k = 0; k < 5; ++k) w.env.inject_task(0, Urgency::kStandard);
  for (int k = 0; k < 2; ++k) w.env.inject_task(1, Urgency::kStandard);
  w.step({kStay});
  // I <- max(0, I - rho * (1 + waiting / 10))
  EXPECT_NEAR(w.env.inventory(0), 10.0 - 0.1 * (1.0 + 5 / 10.0), 1e-12);
  EXPECT_NEAR(w.env.inventory(1), 10.0 - 0.1 * (1.0 + 2 / 10.0), 1e-12);
  w.step({kStay});
  EXPECT_NEAR(w.env.inventory(0), 10.0 - 2 * 0.15, 1e-12);
}

TEST(Inventory, RestockTasksHaveNoPatient) {
  World w(consuming(0.1));
  w.place(0, kOpen);
  w.env.inject_task(0, Urgency::kStandard, /*restock=*/true);
  w.step({kStay});
  EXPECT_NEAR(w.env.inventory(0), 9.9, 1e-12);
  EXPECT_FALSE(w.env.active_tasks()[0].patient_alive);
}

TEST(Inventory, CarriedPatientStillWaits) {
  // The patient waits for its task until it is delivered, carried or not.
  World w(consuming(0.1));
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});  // UAV 0 picks it up on depot 0
  ASSERT_EQ(w.env.uavs()[0].task_id, 0);
  EXPECT_NEAR(w.env.inventory(0), 10.0 - 0.11, 1e-12);
  w.step({kStay});
  EXPECT_NEAR(w.env.inventory(0), 10.0 - 0.22, 1e-12);
}

TEST(Inventory, NeverBelowZeroAndUrgentRestockWhenEmpty) {
  World w(consuming(0.1));
  w.place(0, kOpen);
  w.env.set_inventory(0, 0.05);
  w.step({kStay});
  EXPECT_DOUBLE_EQ(w.env.inventory(0), 0.0);
  const Task* r = restock_of(w.env, 0);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->urgency, Urgency::kUrgent);  // I == 0
  EXPECT_EQ(r->deadline_step, 1 + 10);
}

TEST(Inventory, RestockRaisedBelowThreshold) {
  World w(consuming(0.0));
  w.place(0, kOpen);
  w.env.set_inventory(0, 1.999);
  w.env.set_inventory(1, 2.0);  // not below the threshold
  w.step({kStay});
  ASSERT_EQ(w.env.active_tasks().size(), 1u);
  const Task& r = w.env.active_tasks()[0];
  EXPECT_TRUE(r.restock);
  EXPECT_FALSE(r.patient_alive);
  EXPECT_EQ(r.target_clinic, 0);
  EXPECT_EQ(r.urgency, Urgency::kStandard);  // I > 0
  EXPECT_EQ(r.source_depot, w.scenario->source_depot(0));
  EXPECT_EQ(r.source_depot, 0);
  EXPECT_EQ(r.created_step, 1);
  EXPECT_EQ(r.deadline_step, 1 + 20);
  EXPECT_EQ(r.holder, -1);
  EXPECT_EQ(w.env.metrics().restocks_created, 1);
  EXPECT_EQ(w.env.metrics().tasks_created, 1);
}

TEST(Inventory, RestockSourcedAtTheNearestDepot) {
  World w(consuming(0.0));
  w.place(0, kOpen);
  w.env.set_inventory(1, 0.5);
  w.step({kStay});
  const Task* r = restock_of(w.env, 1);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->source_depot, 1);
}

TEST(Inventory, RestockThresholdIsConfigurable) {
  EnvConfig c = consuming(0.0);
  c.restock_threshold = 6.0;
  World w(c);
  w.place(0, kOpen);
  w.env.set_inventory(0, 5.5);
  w.step({kStay});
  EXPECT_EQ(count_restocks(w.env, 0), 1);
  EXPECT_EQ(count_restocks(w.env, 1), 0);
}

TEST(Inventory, OnlyOneOpenRestockPerClinic) {
  World w(consuming(0.1));
  w.place(0, kOpen);
  w.env.set_inventory(0, 1.0);
  for (int k = 0; k < 15; ++k) {
    w.step({kStay});
    EXPECT_EQ(count_restocks(w.env, 0), 1) << "t = " << w.env.step_count();
  }
  EXPECT_EQ(w.env.metrics().restocks_created, 1);
}

TEST(Inventory, ExpiredRestockIsRaisedAgainTheSameStep) {
  World w(consuming(0.0));
  w.place(0, kOpen);
  w.env.set_inventory(0, 1.0);
  w.step({kStay});  // restock raised at t = 1, deadline 21
  const int first = restock_of(w.env, 0)->id;
  while (w.env.step_count() < 22) w.step({kStay});
  // Phase 4 expires it, phase 5 raises a new one.
  EXPECT_EQ(w.env.metrics().expired, 1);
  const Task* again = restock_of(w.env, 0);
  ASSERT_NE(again, nullptr);
  EXPECT_NE(again->id, first);
  EXPECT_EQ(again->created_step, 22);
  EXPECT_EQ(w.env.metrics().deaths, 0);
}

TEST(Inventory, RestockCountsAgainstMaxActive) {
  EnvConfig c = consuming(0.0);
  c.max_active = 2;
  World w(c);
  w.place(0, kOpen);
  w.env.inject_task(1, Urgency::kUrgent);  // expire at t = 11
  w.env.inject_task(1, Urgency::kStandard);
  w.env.set_inventory(0, 1.0);
  for (int t = 1; t <= 10; ++t) {
    w.step({kStay});
    EXPECT_EQ(count_restocks(w.env, 0), 0);  // no room
    EXPECT_EQ(w.env.active_tasks().size(), 2u);
  }
  w.step({kStay});  // t = 11: the urgent task expires, making room
  EXPECT_EQ(count_restocks(w.env, 0), 1);
  EXPECT_EQ(w.env.active_tasks().size(), 2u);
  EXPECT_EQ(w.env.inject_task(0, Urgency::kCritical), -1);  // full again
}

// UAV 0 picks up the clinic-0 task on depot 0 at t = 1 and lands on clinic 0 at t = 6.
void carry_to_clinic0(World& w) {
  w.step({kStay});
  ASSERT_GE(w.env.uavs()[0].task_id, 0);
  for (int k = 0; k < 5; ++k) w.step({kNorth});
  ASSERT_EQ(w.env.uavs()[0].cell, kClinic0);
  ASSERT_EQ(w.env.metrics().delivered, 1);
}

TEST(Inventory, PatientDeliveryAddsUnitsPerDelivery) {
  World w(consuming(0.0));
  w.env.inject_task(0, Urgency::kStandard);
  carry_to_clinic0(w);
  EXPECT_DOUBLE_EQ(w.env.inventory(0), 11.0);
  EXPECT_DOUBLE_EQ(w.env.inventory(1), 10.0);
}

TEST(Inventory, RestockDeliveryAddsRestockUnitsAndClosesIt) {
  World w(consuming(0.0));
  w.env.set_inventory(0, 1.5);
  w.env.inject_task(0, Urgency::kStandard, /*restock=*/true);
  carry_to_clinic0(w);
  EXPECT_DOUBLE_EQ(w.env.inventory(0), 6.5);
  EXPECT_EQ(count_restocks(w.env, 0), 0);
}

TEST(Inventory, DeliveredRestockThatLeavesStockLowIsReRaisedTheSameStep) {
  EnvConfig c = consuming(0.0);
  c.restock_units = 0.25;
  World w(c);
  w.env.set_inventory(0, 1.0);
  w.env.inject_task(0, Urgency::kStandard, /*restock=*/true);  // open: none raised at t = 1
  w.step({kStay});
  EXPECT_EQ(w.env.metrics().restocks_created, 1);
  for (int k = 0; k < 5; ++k) w.step({kNorth});
  ASSERT_EQ(w.env.metrics().delivered, 1);
  EXPECT_DOUBLE_EQ(w.env.inventory(0), 1.25);
  const Task* again = restock_of(w.env, 0);
  ASSERT_NE(again, nullptr);  // the delivery closed it; 1.25 < 2 raises another
  EXPECT_EQ(again->created_step, 6);
  EXPECT_EQ(w.env.metrics().restocks_created, 2);
}

}  // namespace
}  // namespace uavmarl
