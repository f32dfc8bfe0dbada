// The mission-length lower bound (core/eval/mission_bound.h): on hand-built task sequences
// it is the hand-computed k-th earliest delivery step; with fewer than k tasks it is NaN;
// and no evaluated episode of any policy (random, greedy, a trained checkpoint), at any
// fleet size, ever ends its mission before it.
#include "core/eval/mission_bound.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/eval/evaluator.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/builtin_registry.h"

namespace uavmarl {
namespace {

EnvConfig quota(int k) {
  EnvConfig config;
  config.tasks_to_complete = k;
  return config;
}

// Tasks (created step, trip cells): (0, 5) -> 6, (2, 1) -> 4, (3, 0) -> 4, (10, 2) -> 13.
// Sorted earliest deliveries 4, 4, 6, 13: the third is 6.
TEST(MissionBound, KthEarliestDeliveryOfHandBuiltTasks) {
  const EnvConfig config = quota(3);
  MissionBoundTracker tracker(config);
  tracker.add_task(0, 5);
  tracker.add_task(2, 1);
  tracker.add_task(3, 0);
  tracker.add_task(10, 2);
  const MissionBound b = tracker.bound();
  EXPECT_EQ(b.steps, 6.0);
  EXPECT_DOUBLE_EQ(b.time_s, 6.0 * config.step_s() + config.service_s);
  // A fourth delivery can land at 13 at the earliest.
  MissionBoundTracker four(quota(4));
  for (const auto [c, d] : {std::pair{0, 5}, {2, 1}, {3, 0}, {10, 2}}) four.add_task(c, d);
  EXPECT_EQ(four.bound().steps, 13.0);
}

TEST(MissionBound, FewerTasksThanTheQuotaHaveNoBound) {
  MissionBoundTracker tracker(quota(3));
  tracker.add_task(0, 1);
  tracker.add_task(1, 1);
  EXPECT_TRUE(std::isnan(tracker.bound().steps));
  EXPECT_TRUE(std::isnan(tracker.bound().time_s));
  tracker.add_task(50, 4);
  EXPECT_EQ(tracker.bound().steps, 55.0);
  tracker.clear();
  EXPECT_TRUE(std::isnan(tracker.bound().steps));
}

// Every successful episode's length and time against its bound, for one policy.
void expect_never_beaten(const EvaluationResult& result, const char* what) {
  ASSERT_EQ(result.bounds.size(), result.episodes.size());
  int successes = 0;
  for (size_t e = 0; e < result.episodes.size(); ++e) {
    const EpisodeMetrics& m = result.episodes[e];
    if (!m.success) continue;
    ++successes;
    EXPECT_GE(m.steps, result.bounds[e].steps) << what << ", episode " << e;
    EXPECT_GE(m.mission_time_s, result.bounds[e].time_s - 1e-9) << what << ", episode " << e;
  }
  EXPECT_GT(successes, 0) << what << ": no successful episode to check";
}

TEST(MissionBound, NoEpisodeOfAHeuristicEverBeatsIt) {
  const Registry& registry = test::builtin_registry();
  for (const int fleet : {2, 8, 16, 30}) {
    EnvConfig config;
    config.fleet_size = fleet;
    const auto scenario = Scenario::load(config);
    EvaluationOptions options;
    options.episodes = 100;
    options.seed = 11;
    expect_never_beaten(evaluate(config, scenario, registry.policy("greedy").make, options),
                        "greedy");
  }
}

// A learned policy, trained on the tiny world, where missions are short and trips few cells.
TEST(MissionBound, NoEpisodeOfATrainedPolicyEverBeatsIt) {
  test::ScratchDir dir;
  const auto trained = test::run_uavmarl(
      "train " + test::kTinyWorld +
          " --algo ppo --ppo.hidden 64,64 --ppo.lr 1e-3 --ppo.num_epochs 8 "
          "--ppo.train_batch_size 2000 --train.workers 4 --train.env_steps 60000 --episodes 200 "
          "--seed 5 --quiet --out t.h5",
      dir.path());
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  auto file = h5::File::open_read_only(dir.file("t.h5"));
  const auto success = h5::read_column<bool>(file, "eval/episodes", "success");
  const auto steps = h5::read_column<int64_t>(file, "eval/episodes", "steps");
  const auto bound = h5::read_column<double>(file, "eval/episodes", "mission_bound_steps");
  const auto ratio = h5::read_column<double>(file, "eval/episodes", "mission_over_bound");
  ASSERT_EQ(bound.size(), steps.size());
  int successes = 0;
  for (size_t e = 0; e < steps.size(); ++e) {
    if (!success[e]) {
      EXPECT_TRUE(std::isnan(ratio[e])) << e;
      continue;
    }
    ++successes;
    EXPECT_GE(static_cast<double>(steps[e]), bound[e]) << "episode " << e;
    EXPECT_DOUBLE_EQ(ratio[e], steps[e] / bound[e]) << "episode " << e;
  }
  EXPECT_GT(successes, 0);
}

}  // namespace
}  // namespace uavmarl
