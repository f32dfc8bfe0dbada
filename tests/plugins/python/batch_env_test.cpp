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

#include "core/error.h"
#include "core/eval/evaluator.h"
#include "plugins/python/batch_env.h"
#include "plugins/python/batch_policy.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/builtin_registry.h"

namespace uavmarl::python {
namespace {

const Registry& registry() { return test::builtin_registry(); }

EnvConfig small_world(int fleet) {
  EnvConfig c;  // Brussels
  c.fleet_size = fleet;
  c.max_steps = 60;  // episodes end, and the batch resets them, within the tests' steps
  return c;
}

// Steps BATCH with POLICY until the first EPISODES evaluation episodes have ended; their
// metrics by episode index.
std::map<uint64_t, EpisodeMetrics> play(const std::shared_ptr<BatchEnv>& shared,
                                        BatchPolicy& policy, uint64_t episodes) {
  BatchEnv& batch = *shared;
  std::map<uint64_t, EpisodeMetrics> finished;
  while (finished.size() < episodes) {
    const auto actions = policy.act_env(shared, false);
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
    const auto batch = std::make_shared<BatchEnv>(config, scenario, BatchOptions{3, 11, 1, true});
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

TEST(BatchPolicy, KeepsTheRowsOfEveryBatchItAlternatesBetween) {
  // A stochastic heuristic's rows carry RNGs seeded per episode: alternating between two
  // batches must not restart them, so each batch plays what it plays alone.
  const EnvConfig config = small_world(3);
  const auto scenario = Scenario::load(config);
  auto make = [&](uint64_t seed) {
    return std::make_shared<BatchEnv>(config, scenario, BatchOptions{2, seed, 1, true});
  };
  const auto alone_a = play(make(1), *BatchPolicy::heuristic("random", registry()), 4);
  const auto alone_b = play(make(2), *BatchPolicy::heuristic("random", registry()), 4);
  const auto a = make(1);
  const auto b = make(2);
  const auto policy = BatchPolicy::heuristic("random", registry());
  std::map<uint64_t, EpisodeMetrics> together_a, together_b;
  while (together_a.size() < 4 || together_b.size() < 4) {
    for (auto [batch, finished] :
         {std::pair{a.get(), &together_a}, std::pair{b.get(), &together_b}}) {
      const auto actions = policy->act_env(batch == a.get() ? a : b, false);
      std::copy(actions.begin(), actions.end(), batch->action_buffer().begin());
      batch->step();
      for (int k = 0; k < batch->num_envs(); ++k) {
        if (batch->truncated()[k] || batch->terminated()[k]) {
          (*finished)[batch->finished_episode(k)] = batch->finished_metrics(k);
        }
      }
    }
  }
  for (uint64_t e = 0; e < 4; ++e) {
    EXPECT_EQ(together_a.at(e).episode_return, alone_a.at(e).episode_return) << e;
    EXPECT_EQ(together_b.at(e).episode_return, alone_b.at(e).episode_return) << e;
  }
  EXPECT_NE(alone_a.at(0).episode_return, alone_b.at(0).episode_return);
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
    const auto batch =
        std::make_shared<BatchEnv>(config, Scenario::load(config), BatchOptions{6, 1, 1, true});
    const auto policy = BatchPolicy::heuristic(name, registry());
    auto step = [&] {
      const auto actions = policy->act_env(batch, false);
      std::copy(actions.begin(), actions.end(), batch->action_buffer().begin());
      batch->step();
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
