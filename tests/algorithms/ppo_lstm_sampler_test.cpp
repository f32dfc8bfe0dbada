// ppo-lstm's sampler on the tiny world (tests/algorithms/data/tiny.ini: 2 UAVs, episodes
// time out at 100 steps): 2 environments, so 4 agents, fragments of 130 steps, chunks of
// at most 20. Checked on real rollouts: the chunks tile every agent's steps, are cut at
// its episode ends and every 20 steps and never span an episode; the state stored for
// each chunk is the one sampling had at its first step (replaying the chunk from it
// gives the sampled logits again), zero at episode starts, carried across fragments;
// the evaluation policy resets each UAV's state at begin_episode(); the recurrent states
// round-trip through a checkpoint group.
#include "algorithms/ppo_lstm/ppo_lstm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/config/ini_source.h"
#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

constexpr int kFragment = 130, kMaxLen = 20, kCell = 6;

config::Schema lstm_schema() {
  config::Schema schema;
  config::declare_run_keys(schema);
  declare_train_keys(schema);
  declare_env_keys(schema);
  declare_ppo_lstm_keys(schema);
  return schema;
}

struct TinyLstm {
  config::Config config{lstm_schema()};
  EnvConfig env;
  std::shared_ptr<const Scenario> scenario;
  std::unique_ptr<PpoLstm> algorithm;

  explicit TinyLstm(int cell = kCell) {
    const std::string data = std::string(UAVMARL_SOURCE_DIR) + "/tests/algorithms/data/";
    config::apply_ini_file(config, data + "tiny.ini");
    const auto set = [&](const char* key, const std::string& value) {
      config.set(key, value, "test");
    };
    set("scenario.file", data + "tiny_scenario.csv");
    set("train.workers", "1");
    set("train.envs_per_worker", "2");
    set("ppo_lstm.rollout_fragment_length", std::to_string(kFragment));
    set("ppo_lstm.minibatch_size", "40");
    set("ppo_lstm.num_epochs", "2");
    set("ppo_lstm.hidden", "8");
    set("ppo_lstm.cell_size", std::to_string(cell));
    env = env_config_from(config);
    scenario = Scenario::load(env);
    algorithm = std::make_unique<PpoLstm>(TrainContext{config, env, scenario, 7});
  }
};

bool all_zero(std::span<const float> values) {
  for (float v : values) {
    if (v != 0.0f) return false;
  }
  return true;
}

TEST(PpoLstmSampler, ChunksTileEachAgentsStepsAndBreakAtEpisodeEndsAndEvery20Steps) {
  TinyLstm tiny;
  PpoLstm& algo = *tiny.algorithm;
  EXPECT_EQ(algo.fragment_length(), kFragment);
  EXPECT_EQ(algo.chunks_per_minibatch(), 2);  // 40 / 20
  IterationStats stats;
  algo.collect(stats);
  const auto ends = algo.rollout_episode_end();
  const int agents = 4;
  std::vector<int> next_step(agents, 0);  // chunks open in time order for each agent
  int episode_starts = 0;
  for (const SequenceChunk& chunk : algo.chunks()) {
    ASSERT_EQ(chunk.start, next_step[chunk.agent]) << "a gap or an overlap";
    ASSERT_GE(chunk.length, 1);
    ASSERT_LE(chunk.length, kMaxLen);
    const size_t first = static_cast<size_t>(chunk.agent) * kFragment + chunk.start;
    for (int t = 0; t + 1 < chunk.length; ++t) {
      EXPECT_FALSE(ends[first + t]) << "a chunk spans an episode end";
    }
    const bool last_of_fragment = chunk.start + chunk.length == kFragment;
    const bool ends_episode = ends[first + chunk.length - 1] != 0;
    EXPECT_TRUE(chunk.length == kMaxLen || ends_episode || last_of_fragment);
    const bool starts_episode = chunk.start > 0 && ends[first - 1];
    if (starts_episode) {
      ++episode_starts;
      EXPECT_TRUE(all_zero(algo.chunk_h0(&chunk - algo.chunks().data())));
      EXPECT_TRUE(all_zero(algo.chunk_c0(&chunk - algo.chunks().data())));
    }
    if (chunk.start == 0) {  // a fresh sampler starts from zero too
      EXPECT_TRUE(all_zero(algo.chunk_h0(&chunk - algo.chunks().data())));
    }
    next_step[chunk.agent] += chunk.length;
  }
  for (int a = 0; a < agents; ++a) EXPECT_EQ(next_step[a], kFragment);
  // Random play times out at step 100: chunks 0, 20, .., 80, then 100 and 120.
  EXPECT_EQ(episode_starts, agents);
  EXPECT_EQ(algo.chunks().size(), static_cast<size_t>(agents * 7));
  EXPECT_EQ(stats.episodes.size(), 2u);
}

TEST(PpoLstmSampler, ReplayingAChunkFromItsStoredStateGivesTheSampledLogits) {
  TinyLstm tiny;
  PpoLstm& algo = *tiny.algorithm;
  IterationStats stats;
  algo.collect(stats);
  const nn::Matrix<float> carried_h = algo.sampler_h();
  const nn::Matrix<float> carried_c = algo.sampler_c();
  algo.collect(stats);  // the second fragment starts from the state the first ended with

  const LstmActorCritic<float>& net = algo.network();
  auto trunk = net.trunk.share_parameters();
  auto lstm = net.lstm.share_parameters();
  auto logits = net.logits.share_parameters();
  const int obs_size = Env::observation_size(tiny.env);
  int nonzero_starts = 0;
  double worst = 0;
  for (size_t k = 0; k < algo.chunks().size(); ++k) {
    const SequenceChunk& chunk = algo.chunks()[k];
    nn::Matrix<float> h = nn::ConstMatrixMap<float>(algo.chunk_h0(k).data(), kCell, 1);
    nn::Matrix<float> c = nn::ConstMatrixMap<float>(algo.chunk_c0(k).data(), kCell, 1);
    if (chunk.start == 0) {
      EXPECT_EQ(h, carried_h.col(chunk.agent)) << "agent " << chunk.agent;
      EXPECT_EQ(c, carried_c.col(chunk.agent)) << "agent " << chunk.agent;
    }
    nonzero_starts += h.squaredNorm() > 0;
    for (int t = 0; t < chunk.length; ++t) {
      const size_t sample = static_cast<size_t>(chunk.agent) * kFragment + chunk.start + t;
      const nn::ConstMatrixMap<float> obs(algo.rollout_observations().data() + sample * obs_size,
                                          obs_size, 1);
      lstm.step(trunk.forward(obs), h, c, h, c);
      const auto replayed = logits.forward(h);
      for (int i = 0; i < kActionCount; ++i) {
        const float sampled = algo.rollout_logits()[sample * kActionCount + i];
        worst = std::max(worst, static_cast<double>(std::abs(replayed(i, 0) - sampled)));
      }
    }
  }
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(nonzero_starts, 10);  // chunks cut mid-episode start from a carried state
}

TEST(PpoLstmPolicy, ResetsEveryUavsStateAtEachEpisodeStart) {
  TinyLstm tiny;
  const auto play = [&](Policy& policy, uint64_t seed, int steps) {
    Env env(tiny.env, tiny.scenario);
    env.reset(seed);
    policy.begin_episode(env, seed);
    std::vector<float> obs(static_cast<size_t>(env.fleet_size()) * env.observation_size());
    std::vector<int8_t> actions(env.fleet_size());
    std::vector<float> rewards(env.fleet_size());
    std::vector<int8_t> played;
    for (int t = 0; t < steps && !env.done(); ++t) {
      env.write_observations(obs);
      policy.act(env, obs, actions);
      played.insert(played.end(), actions.begin(), actions.end());
      env.step(actions, rewards);
    }
    return played;
  };
  const auto fresh = tiny.algorithm->make_policy(false);
  const auto reused = tiny.algorithm->make_policy(false);
  play(*reused, 11, 37);  // leaves a non-zero state behind
  EXPECT_EQ(play(*fresh, 12, 100), play(*reused, 12, 100));
}

TEST(PpoLstmSampler, RecurrentStatesRoundTripThroughACheckpointGroup) {
  test::ScratchDir dir;
  TinyLstm tiny;
  IterationStats stats;
  tiny.algorithm->collect(stats);
  ASSERT_GT(tiny.algorithm->sampler_h().squaredNorm(), 0);
  {
    auto file = h5::File::create(dir.file("state.h5"));
    tiny.algorithm->save_recurrent_state(h5::require_group(file, "sampler/recurrent"));
  }
  TinyLstm other;
  auto file = h5::File::open_read_only(dir.file("state.h5"));
  other.algorithm->load_recurrent_state(h5::open_group(file, "sampler/recurrent"));
  EXPECT_EQ(other.algorithm->sampler_h(), tiny.algorithm->sampler_h());
  EXPECT_EQ(other.algorithm->sampler_c(), tiny.algorithm->sampler_c());

  TinyLstm wider(kCell + 1);
  try {
    wider.algorithm->load_recurrent_state(h5::open_group(file, "sampler/recurrent"));
    FAIL() << "a state of another cell size was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("ppo_lstm.cell_size"), std::string::npos) << e.what();
  }
}

TEST(PpoLstmCheckpoint, LearnerStateRoundTripsBitForBit) {
  test::ScratchDir dir;
  TinyLstm trained;
  const IterationStats stats = trained.algorithm->train_iteration();
  ASSERT_EQ(stats.scalars.size(), 6u);
  EXPECT_GT(stats.scalars[3], 0.0);  // it learned: the policy moved
  TinyLstm restored;
  {
    auto file = h5::File::create(dir.file("learner.h5"));
    trained.algorithm->save(h5::require_group(file, "a"));
  }
  {
    auto file = h5::File::open_read_only(dir.file("learner.h5"));
    restored.algorithm->load(h5::open_group(file, "a"));
  }
  {
    auto file = h5::File::create(dir.file("again.h5"));
    restored.algorithm->save(h5::require_group(file, "b"));
  }
  auto a_file = h5::File::open_read_only(dir.file("learner.h5"));
  auto b_file = h5::File::open_read_only(dir.file("again.h5"));
  const auto a = h5::open_group(a_file, "a");
  const auto b = h5::open_group(b_file, "b");
  const auto& params = trained.algorithm->network().params;
  for (size_t i = 0; i < params.size(); ++i) {
    EXPECT_EQ(params[i].value, restored.algorithm->network().params[i].value) << params[i].name;
    for (const std::string prefix : {"parameters/", "adam/exp_avg/", "adam/exp_avg_sq/"}) {
      EXPECT_EQ(h5::read_array<float>(a, prefix + params[i].name).data,
                h5::read_array<float>(b, prefix + params[i].name).data)
          << prefix << params[i].name;
    }
  }
  EXPECT_EQ(h5::read_int_attr(h5::open_group(a, "adam"), "step"),
            h5::read_int_attr(h5::open_group(b, "adam"), "step"));
  EXPECT_GT(h5::read_int_attr(h5::open_group(b, "adam"), "step"), 0);
  EXPECT_EQ(h5::read_array<uint64_t>(a, "rng_state").data,
            h5::read_array<uint64_t>(b, "rng_state").data);
  EXPECT_EQ(h5::read_double_attr(a, "kl_coeff"), h5::read_double_attr(b, "kl_coeff"));
  EXPECT_NE(h5::read_double_attr(b, "kl_coeff"), 0.2);  // adapted after the iteration
}

}  // namespace
}  // namespace uavmarl
