// The Python module's batch and policy (plugins/python/batch_env.h, batch_policy.h) in C++,
// without Python: a batch of seed S plays the episodes of evaluate() (the seed rule of
// `uavmarl eval`), resets finished environments in place, steps the same on 1 and 2
// threads, holds an ended episode without auto-reset, and neither stepping it nor a policy
// acting on it allocates (plugins/python/README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include "algorithms/register_builtin.h"
#include "core/error.h"
#include "core/eval/evaluator.h"
#include "plugins/plugin_loader.h"
#include "plugins/python/batch_env.h"
#include "plugins/python/batch_policy.h"
#include "tests/support/allocation_counter.h"

namespace uavmarl::python {
namespace {

const Registry& registry() {
  static const Registry* r = [] {
    auto* built = new Registry;
    register_builtin_algorithms(*built);
    load_plugins_from(*built, UAVMARL_PLUGIN_DIR);
    return built;
  }();
  return *r;
}

EnvConfig small_world(int fleet) {
  EnvConfig c;  // Brussels
  c.fleet_size = fleet;
  c.max_steps = 60;  // episodes end, and the batch resets them, within the tests' steps
  return c;
}

// Steps BATCH with POLICY until the first EPISODES evaluation episodes have ended; their
// metrics by episode index.
std::map<uint64_t, EpisodeMetrics> play(BatchEnv& batch, BatchPolicy& policy, uint64_t episodes) {
  std::map<uint64_t, EpisodeMetrics> finished;
  while (finished.size() < episodes) {
    const auto actions = policy.act_env(batch, false);
    std::copy(actions.begin(), actions.end(), batch.action_buffer().begin());
    batch.step();
    for (int k = 0; k < batch.num_envs(); ++k) {
      if ((batch.terminated()[k] || batch.truncated()[k]) && batch.finished_episode(k) < episodes) {
        finished[batch.finished_episode(k)] = batch.finished_metrics(k);
      }
    }
  }
  return finished;
}

TEST(BatchEnv, PlaysTheEpisodesOfAnEvaluationWithTheSameSeed) {
  for (const char* name : {"random", "greedy"}) {
    const EnvConfig config = small_world(4);
    const auto scenario = Scenario::load(config);
    EvaluationOptions options;
    options.episodes = 7;
    options.seed = 11;
    const EvaluationResult expected =
        evaluate(config, scenario, registry().policy(name).make, options);
    BatchEnv batch(config, scenario, {3, 11, 1, true});
    const auto policy = BatchPolicy::heuristic(name, registry());
    const auto played = play(batch, *policy, 7);
    for (int e = 0; e < 7; ++e) {
      const EpisodeMetrics& a = expected.episodes[e];
      const EpisodeMetrics& b = played.at(e);
      EXPECT_EQ(a.seed, b.seed) << name << " episode " << e;
      EXPECT_EQ(a.seed, evaluation_episode_seed(11, e));
      EXPECT_EQ(a.steps, b.steps) << name << " episode " << e;
      EXPECT_EQ(a.delivered, b.delivered) << name << " episode " << e;
      EXPECT_EQ(a.episode_return, b.episode_return) << name << " episode " << e;
      EXPECT_EQ(a.reward_by_row, b.reward_by_row) << name << " episode " << e;
    }
  }
}

TEST(BatchEnv, ResetsAFinishedEnvironmentInPlaceWithItsNextEpisode) {
  BatchEnv batch(small_world(2), Scenario::load(small_world(2)), {3, 5, 1, true});
  std::fill(batch.action_buffer().begin(), batch.action_buffer().end(), int8_t{kStay});
  for (int t = 0; t < 59; ++t) batch.step();
  EXPECT_EQ(std::count(batch.truncated().begin(), batch.truncated().end(), 1), 0);
  batch.step();  // the 60th: every episode times out
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(batch.truncated()[k]);
    EXPECT_EQ(batch.finished_episode(k), static_cast<uint64_t>(k));
    EXPECT_EQ(batch.finished_metrics(k).steps, 60);
    EXPECT_EQ(batch.episode(k), static_cast<uint64_t>(k + 3));  // k + E
    EXPECT_EQ(batch.episode_seed(k), evaluation_episode_seed(5, k + 3));
    EXPECT_EQ(batch.env(k).step_count(), 0);
  }
}

TEST(BatchEnv, StepsTheSameOnOneAndTwoThreads) {
  const EnvConfig config = small_world(8);
  const auto scenario = Scenario::load(config);
  BatchEnv one(config, scenario, {9, 3, 1, true});
  BatchEnv two(config, scenario, {9, 3, 2, true});
  EXPECT_EQ(two.threads(), 2);
  Rng rng(1);
  for (int t = 0; t < 150; ++t) {
    for (size_t i = 0; i < one.action_buffer().size(); ++i) {
      one.action_buffer()[i] = two.action_buffer()[i] = static_cast<int8_t>(rng.below(5));
    }
    one.step();
    two.step();
    ASSERT_TRUE(std::equal(one.rewards().begin(), one.rewards().end(), two.rewards().begin()));
    ASSERT_TRUE(std::equal(one.observations().begin(), one.observations().end(),
                           two.observations().begin()));
  }
}

TEST(BatchEnv, WithoutAutoResetAnEndedEpisodeWaitsForItsReset) {
  EnvConfig config = small_world(2);
  config.max_steps = 5;
  BatchEnv batch(config, Scenario::load(config), {1, 2, 1, false});
  for (int t = 0; t < 5; ++t) batch.step();
  EXPECT_TRUE(batch.truncated()[0]);
  EXPECT_EQ(batch.episode(0), 0u);  // still the ended one
  EXPECT_TRUE(std::equal(batch.observations().begin(), batch.observations().end(),
                         batch.final_observations().begin()));
  EXPECT_THROW(batch.step(), std::logic_error);
  batch.reset_env(0, 1);
  EXPECT_FALSE(batch.truncated()[0]);
  batch.step();
  EXPECT_EQ(batch.env(0).step_count(), 1);
  EXPECT_THROW(batch.reset_env(1, 0), std::out_of_range);
  EXPECT_THROW(BatchEnv(config, Scenario::load(config), {0, 2, 1, true}), UsageError);
  EXPECT_THROW(BatchEnv(config, Scenario::load(config), {1, 2, -1, true}), UsageError);
}

TEST(BatchEnv, NeitherSteppingNorActingAllocates) {
  for (const char* name : {"random", "greedy"}) {
    const EnvConfig config = small_world(8);
    BatchEnv batch(config, Scenario::load(config), {6, 1, 1, true});
    const auto policy = BatchPolicy::heuristic(name, registry());
    auto step = [&] {
      const auto actions = policy->act_env(batch, false);
      std::copy(actions.begin(), actions.end(), batch.action_buffer().begin());
      batch.step();
    };
    step();  // the policy's instances and buffers are made on first use
    long allocations = 0;
    {
      test::AllocationCounter counter;
      for (int t = 0; t < 200; ++t) step();  // through three auto-resets of every environment
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0) << name;
  }
}

}  // namespace
}  // namespace uavmarl::python
