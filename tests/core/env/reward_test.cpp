// core/env/RULES.md section 5: every row of the reward table, with the expected value of each
// step computed by hand from the defaults (paper Table II).
#include <gtest/gtest.h>

#include <numeric>

#include "core/env/env.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::kClinic1;
using envtest::kDepot0;
using envtest::kDepot1;
using envtest::quiet_config;
using envtest::World;

constexpr Cell kNearClinic{5, 7};  // 2 cells north of depot 0, supplied by it

// Reward layout: depot 0 (5,5), depot 1 (24,24), clinic 0 (5,7), clinic 1 (24,19).
World reward_world(int fleet = 1, EnvConfig c = quiet_config(1)) {
  c.fleet_size = fleet;
  return World(c, {kDepot0, kDepot1}, {kNearClinic, kClinic1});
}

float R(double x) { return static_cast<float>(x); }

// The components of a step, as named in the table.
constexpr double kDelivery = 50.0, kCritical = 20.0, kUrgent = 10.0, kEarly = 5.0;
constexpr double kViolation = -15.0, kMortality = -20.0, kProximity = 0.2;
constexpr double kPickup = 5.0, kClaim = 3.0, kReduction = 0.3, kProgress = 0.5;
constexpr double kRefill = 1.0, kDepotVisit = 2.0, kMove = -0.001, kIdle = -0.01;

// Injects one task for clinic 0 at t = 0, picks it up at t = 1 on depot 0 and carries it
// north, landing on clinic 0 at t = 3. Returns the rewards of UAV 0 at t = 1, 2, 3.
std::vector<float> deliver_at_3(World& w, Urgency u) {
  w.env.inject_task(0, u);
  std::vector<float> r;
  w.step({kStay});
  r.push_back(w.rewards[0]);
  w.step({kNorth});
  r.push_back(w.rewards[0]);
  w.step({kNorth});
  r.push_back(w.rewards[0]);
  EXPECT_EQ(w.env.metrics().delivered_on_time, 1);
  return r;
}

TEST(Reward, StandardDeliveryOnTimeWithEarlyBonus) {
  World w = reward_world();
  const auto r = deliver_at_3(w, Urgency::kStandard);
  EXPECT_FLOAT_EQ(r[0], R(kPickup));  // no claim for a standard task
  EXPECT_FLOAT_EQ(r[1], R(kMove + kReduction + kProgress));
  // deadline 20: early 5 * (20 - 3) / 20 = 4.25
  EXPECT_FLOAT_EQ(r[2], R(kMove + kReduction + kProgress + kDelivery + kEarly * 17.0 / 20.0));
}

TEST(Reward, CriticalDeliveryOnTimeGetsBonusClaimAndEarly) {
  World w = reward_world();
  const auto r = deliver_at_3(w, Urgency::kCritical);
  EXPECT_FLOAT_EQ(r[0], R(kPickup + kClaim));
  // deadline 5: early 5 * (5 - 3) / 5 = 2
  EXPECT_FLOAT_EQ(r[2], R(kMove + kReduction + kProgress + kDelivery + kCritical + 2.0));
  EXPECT_FLOAT_EQ(r[2], 72.799f);
}

TEST(Reward, UrgentDeliveryOnTimeGetsBonusClaimAndEarly) {
  World w = reward_world();
  const auto r = deliver_at_3(w, Urgency::kUrgent);
  EXPECT_FLOAT_EQ(r[0], R(kPickup + kClaim));
  // deadline 10: early 5 * (10 - 3) / 10 = 3.5
  EXPECT_FLOAT_EQ(r[2], R(kMove + kReduction + kProgress + kDelivery + kUrgent + 3.5));
  EXPECT_FLOAT_EQ(r[2], 64.299f);
}

TEST(Reward, EarlyBonusDividesByTheClassDeadline) {
  EnvConfig c = quiet_config(1);
  c.deadline_steps = {5, 16, 20};
  World w = reward_world(1, c);
  const auto r = deliver_at_3(w, Urgency::kUrgent);
  // 5 * (16 - 3) / 16 = 4.0625
  EXPECT_FLOAT_EQ(r[2], R(kMove + kReduction + kProgress + kDelivery + kUrgent + 4.0625));
}

TEST(Reward, LateDeliveryGetsTheDeliveryAloneAndTheViolationWentToTheHolder) {
  World w = reward_world(2);
  w.place(1, kDepot1);
  w.env.inject_task(0, Urgency::kCritical);  // deadline 5
  w.step({kStay, kStay});                    // t = 1: pickup
  w.step({kEast, kStay});                    // t = 2: (6,5), away from (5,7)
  EXPECT_FLOAT_EQ(w.rewards[0], R(kMove));
  for (int t = 3; t <= 5; ++t) w.step({kStay, kStay});
  EXPECT_FLOAT_EQ(w.rewards[0], R(kIdle));
  w.step({kStay, kStay});  // t = 6: goes late
  EXPECT_FLOAT_EQ(w.rewards[0], R(kIdle + kViolation + kMortality));
  EXPECT_FLOAT_EQ(w.rewards[1], 0.0f);
  w.step({kNorth, kStay});  // (6,6)
  EXPECT_FLOAT_EQ(w.rewards[0], R(kMove + kReduction + kProgress));
  w.step({kNorth, kStay});  // (6,7)
  w.step({kWest, kStay});   // (5,7): late delivery at t = 9
  EXPECT_FLOAT_EQ(w.rewards[0], R(kMove + kReduction + kProgress + kDelivery));
  EXPECT_EQ(w.env.metrics().delivered_late, 1);
  EXPECT_EQ(w.env.metrics().latency_steps_sum, 9);
}

TEST(Reward, PendingViolationSplitEquallyOverAllUavs) {
  World w = reward_world(4);
  for (int i = 0; i < 4; ++i) w.place(i, kDepot1);  // 38 cells away: no proximity
  w.env.inject_task(0, Urgency::kUrgent);           // expires at t = 11
  for (int t = 1; t <= 11; ++t) w.step_all(kStay);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(w.rewards[i], R(kViolation / 4));
}

TEST(Reward, MortalityOnTopOfTheViolationSplitWhenPending) {
  World w = reward_world(2);
  for (int i = 0; i < 2; ++i) w.place(i, kDepot1);
  w.env.inject_task(0, Urgency::kCritical);  // expires at t = 6
  for (int t = 1; t <= 6; ++t) w.step_all(kStay);
  EXPECT_FLOAT_EQ(w.rewards[0], R((kViolation + kMortality) / 2));
  EXPECT_FLOAT_EQ(w.rewards[1], -17.5f);
}

TEST(Reward, ProximityToTheNearestPendingSource) {
  struct Case {
    Cell at;
    double expected;
  };
  // One pending task at depot 0 (5,5); UAV staying off a depot: idle + proximity.
  const Case cases[] = {
      {{8, 5}, kIdle + kProximity * (1.0 - 3.0 / 10.0)},   // d = 3: 0.14
      {{5, 6}, kIdle + kProximity * (1.0 - 1.0 / 10.0)},   // d = 1: 0.18
      {{10, 9}, kIdle + kProximity * (1.0 - 9.0 / 10.0)},  // d = 9: 0.02
      {{15, 5}, kIdle},                                    // d = 10: 0
      {{20, 8}, kIdle},                                    // d = 18: max(0, ...) = 0
  };
  for (const auto& c : cases) {
    World w = reward_world(2);
    w.place(0, c.at);
    w.place(1, kDepot1);
    w.env.inject_task(0, Urgency::kStandard);
    w.step({kStay, kStay});
    EXPECT_FLOAT_EQ(w.rewards[0], R(c.expected)) << "at (" << c.at.x << "," << c.at.y << ")";
  }
}

TEST(Reward, ProximityUsesTheNearestOfSeveralSourcesAndTheConfiguredRadius) {
  EnvConfig c = quiet_config(1);
  c.reward.proximity_cells = 20;
  World w = reward_world(2, c);
  w.place(0, {15, 5});   // depot 0 at 10, depot 1 at 28
  w.place(1, {22, 24});  // depot 1 at 2
  w.env.inject_task(0, Urgency::kStandard);
  w.env.inject_task(1, Urgency::kStandard);
  w.step({kStay, kStay});
  EXPECT_FLOAT_EQ(w.rewards[0], R(kIdle + kProximity * (1.0 - 10.0 / 20.0)));
  EXPECT_FLOAT_EQ(w.rewards[1], R(kIdle + kProximity * (1.0 - 2.0 / 20.0)));
}

TEST(Reward, NoProximityWhileHoldingATask) {
  World w = reward_world(1);
  w.env.inject_task(0, Urgency::kStandard);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});  // picks one, the other stays pending at depot 0 (d = 0)
  EXPECT_FLOAT_EQ(w.rewards[0], R(kPickup));
  w.step({kEast});  // (6,5), holder: moving away from its clinic, no proximity
  EXPECT_FLOAT_EQ(w.rewards[0], R(kMove));
}

TEST(Reward, PickupAndPriorityClaim) {
  const Urgency classes[] = {Urgency::kCritical, Urgency::kUrgent, Urgency::kStandard};
  const double expected[] = {kPickup + kClaim, kPickup + kClaim, kPickup};
  for (int k = 0; k < 3; ++k) {
    World w = reward_world(1);
    w.env.inject_task(0, classes[k]);
    w.step({kStay});
    EXPECT_FLOAT_EQ(w.rewards[0], R(expected[k])) << "class " << k;
  }
}

TEST(Reward, DistanceReductionTowardTheNearestPendingSource) {
  World w = reward_world(2);
  w.place(0, {9, 5});
  w.place(1, kDepot1);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kWest, kStay});  // d 4 -> 3
  EXPECT_FLOAT_EQ(w.rewards[0], R(kMove + kReduction * 1 + kProximity * 0.7));
  w.step({kEast, kStay});  // d 3 -> 4: no reduction, no progress
  EXPECT_FLOAT_EQ(w.rewards[0], R(kMove + kProximity * 0.6));
  w.step({kNorth, kStay});  // d 4 -> 5
  EXPECT_FLOAT_EQ(w.rewards[0], R(kMove + kProximity * 0.5));
}

TEST(Reward, DistanceReductionTowardTheHeldTasksClinicAndProgress) {
  World w = reward_world(1);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  w.step({kEast});  // (6,5): d to (5,7) 2 -> 3
  EXPECT_FLOAT_EQ(w.rewards[0], R(kMove));
  w.step({kWest});  // back to (5,5): 3 -> 2, onto depot 0 with payload 4 > 2.5
  EXPECT_FLOAT_EQ(w.rewards[0], R(kMove + kReduction + kProgress));
}

TEST(Reward, DistanceReductionAndProgressWeightsAreSeparate) {
  EnvConfig c = quiet_config(1);
  c.reward.distance_reduction = 0.0;
  World w = reward_world(1, c);
  w.env.inject_task(0, Urgency::kStandard);
  w.step({kStay});
  w.step({kNorth});
  EXPECT_FLOAT_EQ(w.rewards[0], R(kMove + kProgress));
  // Progress needs a held task: a free mover gets the distance reduction only.
  EnvConfig c2 = quiet_config(1);
  c2.reward.distance_reduction = 1.5;
  World w2 = reward_world(2, c2);
  w2.place(0, {9, 5});
  w2.place(1, kDepot1);
  w2.env.inject_task(0, Urgency::kStandard);
  w2.step({kWest, kStay});
  EXPECT_FLOAT_EQ(w2.rewards[0], R(kMove + 1.5 + kProximity * 0.7));
}

TEST(Reward, NoDistanceRewardWithoutATarget) {
  World w = reward_world(1);
  w.place(0, {12, 12});
  w.step({kWest});
  EXPECT_FLOAT_EQ(w.rewards[0], R(kMove));
}

TEST(Reward, RefillAtDepot) {
  World w = reward_world(1);
  w.place(0, kDepot0, 3);
  w.step({kStay});
  EXPECT_FLOAT_EQ(w.rewards[0], R(kRefill));
  w.step({kStay});  // payload already max
  EXPECT_FLOAT_EQ(w.rewards[0], 0.0f);
}

TEST(Reward, DepotVisitWhenHalfEmpty) {
  struct Case {
    int payload_max;
    int payload;
    bool visit;
  };
  const Case cases[] = {{5, 0, true}, {5, 2, true}, {5, 3, false}, {4, 2, true}, {4, 3, false}};
  for (const auto& k : cases) {
    EnvConfig c = quiet_config(1);
    c.payload_max = k.payload_max;
    World w = reward_world(1, c);
    w.place(0, {4, 5}, k.payload);
    w.step({kEast});  // onto depot 0 from elsewhere
    EXPECT_FLOAT_EQ(w.rewards[0], R(kMove + (k.visit ? kDepotVisit : 0.0)))
        << k.payload << "/" << k.payload_max;
  }
}

TEST(Reward, NoDepotVisitForStayingOnTheDepot) {
  World w = reward_world(1);
  w.place(0, kDepot0, 1);
  w.step({kStay});
  EXPECT_FLOAT_EQ(w.rewards[0], R(kRefill));  // refill, not a visit
}

TEST(Reward, MovementCostPerMove) {
  World w = reward_world(1);
  w.place(0, {12, 12});
  for (int8_t a : {kNorth, kSouth, kEast, kWest}) {
    w.step({a});
    EXPECT_FLOAT_EQ(w.rewards[0], R(kMove));
  }
}

TEST(Reward, IdleAwayFromADepot) {
  World w = reward_world(1);
  w.place(0, {12, 12});
  w.step({kStay});
  EXPECT_FLOAT_EQ(w.rewards[0], R(kIdle));
  w.place(0, kNearClinic);  // a clinic is not a depot
  w.step({kStay});
  EXPECT_FLOAT_EQ(w.rewards[0], R(kIdle));
  w.place(0, kDepot0);
  w.step({kStay});
  EXPECT_FLOAT_EQ(w.rewards[0], 0.0f);
}

TEST(Reward, ConfiguredWeightsAreUsed) {
  EnvConfig c = quiet_config(1);
  c.reward.delivery = 7.0;
  c.reward.critical_bonus = 0.5;
  c.reward.early = 1.0;
  c.reward.pickup = 0.25;
  c.reward.priority_claim = 0.125;
  c.reward.move_cost = -0.5;
  c.reward.progress = 2.0;
  c.reward.distance_reduction = 4.0;
  World w = reward_world(1, c);
  const auto r = deliver_at_3(w, Urgency::kCritical);
  EXPECT_FLOAT_EQ(r[0], 0.375f);
  EXPECT_FLOAT_EQ(r[1], R(-0.5 + 4.0 + 2.0));
  EXPECT_FLOAT_EQ(r[2], R(-0.5 + 4.0 + 2.0 + 7.0 + 0.5 + 1.0 * 2.0 / 5.0));
}

TEST(Reward, EpisodeReturnIsTheSumOverUavsAndStepsAndLatencyIsReported) {
  EnvConfig c = quiet_config(3);
  c.arrival_rate = 0.3;
  c.max_steps = 60;
  World w = reward_world(3, c);
  std::vector<int8_t> actions(3);
  double sum = 0.0;
  while (!w.env.done()) {
    envtest::seek_policy(w.env, actions);
    w.step(std::span<const int8_t>(actions));
    sum += std::accumulate(w.rewards.begin(), w.rewards.end(), 0.0);
  }
  const EpisodeMetrics& m = w.env.metrics();
  ASSERT_GT(m.delivered, 0);
  EXPECT_NEAR(m.episode_return, sum, 1e-3);
  EXPECT_NEAR(m.return_per_uav(3), sum / 3, 1e-3);
  EXPECT_GT(m.latency_steps_sum, 0);
  EXPECT_DOUBLE_EQ(m.mean_latency_steps(), static_cast<double>(m.latency_steps_sum) / m.delivered);
}

TEST(Reward, LatencyIsDeliveryStepMinusCreationStep) {
  World w = reward_world(1);
  deliver_at_3(w, Urgency::kStandard);
  EXPECT_EQ(w.env.metrics().latency_steps_sum, 3);
  EXPECT_DOUBLE_EQ(w.env.metrics().mean_latency_steps(), 3.0);
}

}  // namespace
}  // namespace uavmarl
