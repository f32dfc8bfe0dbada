// IMPALA's and APPO's actors and learner: the lock-step schedule (fragments, lag, thread
// count), real asynchrony (lag appears, threads stop cleanly even on a full queue, the
// thread budget is kept), checkpoints of the learner, and APPO's target network and KL
// coefficient. The tiny world, 32-32 networks.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "algorithms/appo/appo.h"
#include "algorithms/appo/appo_policy_loss.h"
#include "algorithms/impala/impala.h"
#include "core/exec/threads.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "core/nn/parameter_set.h"
#include "tests/algorithms/async_test_world.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using Overrides = std::vector<std::pair<std::string, std::string>>;

size_t scalar_index(const Algorithm& algorithm, const std::string& name) {
  const auto names = algorithm.scalar_names();
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return static_cast<size_t>(it - names.begin());
}

bool same_values(const nn::ParameterSet<float>& a, const nn::ParameterSet<float>& b) {
  for (size_t i = 0; i < b.size(); ++i) {
    const auto* other = a.find(b[i].name);
    if (!other || other->value != b[i].value) return false;
  }
  return true;
}

TEST(ImpalaLockStep, BatchesAreWholeFragmentsAndTheLagIsFixedBySchedule) {
  // 4 actors x 2 environments, fragments of 50 steps: 100 env steps per fragment, so
  // train_batch_size 500 takes 5 fragments; broadcast every 3 updates: lag v mod 3.
  test::AsyncTestWorld world(
      Overrides{{"train.deterministic", "true"}, {"impala.broadcast_interval", "3"}});
  Impala impala(world.context());
  EXPECT_EQ(impala.fragments_per_batch(), 5);
  const size_t lag = scalar_index(impala, "policy_lag_max");
  const size_t lag_mean = scalar_index(impala, "policy_lag_mean");
  const size_t blocked = scalar_index(impala, "actor_blocked_fraction");
  for (int v = 0; v < 5; ++v) {
    const IterationStats stats = impala.train_iteration();
    EXPECT_EQ(stats.env_steps, 500);
    EXPECT_EQ(stats.agent_steps, 1000);  // 2 UAVs
    EXPECT_EQ(stats.scalars[lag], v % 3) << "update " << v;
    EXPECT_EQ(stats.scalars[lag_mean], v % 3);
    EXPECT_EQ(stats.scalars[blocked], 0.0);
    EXPECT_TRUE(std::isnan(stats.scalars[scalar_index(impala, "kl")]));  // IMPALA: none
    EXPECT_TRUE(std::isfinite(stats.scalars[0]) && std::isfinite(stats.scalars[1]));
  }
  EXPECT_FALSE(impala.asynchronous());
  EXPECT_EQ(impala.weights_version(), 5);
}

TEST(ImpalaLockStep, CountingAgentStepsTakesFewerFragments) {
  // 100 env steps x 2 UAVs = 200 agent steps per fragment: 500 needs 3 fragments.
  test::AsyncTestWorld world(
      Overrides{{"train.deterministic", "true"}, {"train.count_steps_by", "agent_steps"}});
  Impala impala(world.context());
  EXPECT_EQ(impala.fragments_per_batch(), 3);
  EXPECT_EQ(impala.train_iteration().agent_steps, 600);
}

TEST(ImpalaLockStep, SameSeedSameCurveWithOneOrTwoThreads) {
  const std::string& world = test::kTinyWorld;
  test::ScratchDir dir;
  for (const char* algo : {"impala", "appo"}) {
    for (const char* threads : {"1", "2"}) {
      const auto r = test::run_uavmarl(
          "train " + world + " --algo " + algo + " --" + algo + ".hidden 32,32 --train.workers 4 " +
              "--train.deterministic true --train.env_steps 3000 --episodes 2 --quiet --seed 3 " +
              "--threads " + threads + " --out " + algo + threads + ".h5",
          dir.path());
      ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    auto one = h5::File::open_read_only(dir.file(std::string(algo) + "1.h5"));
    auto two = h5::File::open_read_only(dir.file(std::string(algo) + "2.h5"));
    for (const char* field : {"episode_return_mean", "policy_loss", "value_loss", "entropy", "kl",
                              "policy_lag_mean", "weights_version"}) {
      const auto a = h5::read_column<double>(one, "train/curve", field);
      const auto b = h5::read_column<double>(two, "train/curve", field);
      ASSERT_EQ(a.size(), 6u) << algo;  // 3000 / 500
      for (size_t k = 0; k < a.size(); ++k)
        EXPECT_EQ(std::memcmp(&a[k], &b[k], sizeof(double)), 0) << algo << " " << field << " " << k;
    }
  }
}

TEST(ImpalaAsync, ActorsRunAheadOfTheLearnerAndStopCleanlyOnAFullQueue) {
  // Three threads: the learner and two actor threads for four actors. Over 30 updates
  // some fragment must have been sampled with older weights than the learner's.
  test::AsyncTestWorld world(Overrides{{"impala.train_batch_size", "100"}});
  run_with_threads(3, [&] {
    auto impala = std::make_unique<Impala>(world.context());
    const size_t lag = scalar_index(*impala, "policy_lag_max");
    double max_lag = 0;
    int64_t env_steps = 0;
    for (int k = 0; k < 30; ++k) {
      const IterationStats stats = impala->train_iteration();
      max_lag = std::max(max_lag, stats.scalars[lag]);
      env_steps += stats.env_steps;
      for (double s : stats.scalars) EXPECT_FALSE(std::isinf(s));
    }
    EXPECT_TRUE(impala->asynchronous());
    EXPECT_EQ(impala->actor_threads(), 2);  // --threads 3 = learner + 2
    EXPECT_GT(max_lag, 0.0);
    EXPECT_EQ(env_steps, 30 * 100);  // consumed: one 100-step fragment per update
    // Let the actors fill the queue of 16 and wait on it, then destroy: must return.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    impala.reset();
  });
}

TEST(ImpalaAsync, OneThreadFallsBackToLockStep) {
  test::AsyncTestWorld world(Overrides{{"impala.train_batch_size", "100"}});
  run_with_threads(1, [&] {
    Impala impala(world.context());
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(impala.train_iteration().scalars[scalar_index(impala, "policy_lag_max")], 0.0);
    EXPECT_FALSE(impala.asynchronous());
    EXPECT_EQ(impala.actor_threads(), 0);
  });
}

TEST(ImpalaAsync, TheRunsThreadBudgetNotTheArenaBoundsTheActorThreads) {
  // A sweep's cell: its TBB work in a shared arena of 4, a budget of 2 OS threads of its
  // own (the learner's and one actor thread), or of 1 (lock-step, no thread at all).
  test::AsyncTestWorld world(Overrides{{"impala.train_batch_size", "100"}});
  for (const int budget : {1, 2}) {
    run_with_threads(4, [&] {
      TrainContext context = world.context();
      context.threads = budget;
      Impala impala(context);
      impala.train_iteration();
      EXPECT_EQ(impala.actor_threads(), budget - 1) << budget;
      EXPECT_EQ(impala.asynchronous(), budget > 1) << budget;
    });
  }
}

TEST(ImpalaAsync, SavingTheSamplerPausesTheActorsAndTrainingGoesOn) {
  test::AsyncTestWorld world(Overrides{{"impala.train_batch_size", "100"}});
  test::ScratchDir dir;
  run_with_threads(2, [&] {
    Impala impala(world.context());
    impala.train_iteration();
    ASSERT_TRUE(impala.asynchronous());
    {
      auto file = h5::File::create(dir.file("sampler.h5"));
      // The environments' state may not be storable on this branch yet: either way the
      // actors must be resumed.
      try {
        impala.save_sampler(h5::create_group(file, "sampler"));
      } catch (const std::exception&) {
      }
    }
    for (int k = 0; k < 3; ++k) EXPECT_GT(impala.train_iteration().env_steps, 0);
    impala.stop_actors();
    impala.stop_actors();  // idempotent
  });
}

TEST(ImpalaCheckpoint, LoadRestoresWeightsOptimizerAndCounters) {
  test::AsyncTestWorld world(Overrides{{"train.deterministic", "true"}});
  test::ScratchDir dir;
  Impala trained(world.context());
  trained.train_iteration();
  trained.train_iteration();
  {
    auto file = h5::File::create(dir.file("c.h5"));
    trained.save(h5::create_group(file, "checkpoint"));
  }
  Impala restored(world.context());
  auto file = h5::File::open_read_only(dir.file("c.h5"));
  restored.load(h5::open_group(file, "checkpoint"));
  EXPECT_EQ(restored.weights_version(), 2);
  // Same weights: the greedy policies act alike on the same observations.
  const auto a = trained.make_policy(false), b = restored.make_policy(false);
  Env env(world.env, world.scenario);
  env.reset(7);
  std::vector<float> obs(static_cast<size_t>(env.fleet_size()) * env.observation_size());
  std::vector<int8_t> act_a(env.fleet_size()), act_b(env.fleet_size());
  a->begin_episode(env, 1);
  b->begin_episode(env, 1);
  for (int t = 0; t < 20; ++t) {
    env.write_observations(obs);
    a->act(env, obs, act_a);
    b->act(env, obs, act_b);
    EXPECT_EQ(act_a, act_b);
    std::vector<float> rewards(env.fleet_size());
    if (env.step(act_a, rewards).done()) break;
  }
}

TEST(Appo, TheTargetNetworkFollowsThePolicyEveryTargetUpdateFreqUpdates) {
  test::AsyncTestWorld world(
      Overrides{{"train.deterministic", "true"}, {"appo.target_update_freq", "2"}});
  const auto appo_learner = make_appo(world.context());
  Impala& appo = *appo_learner;
  const auto& loss = dynamic_cast<const AppoPolicyLoss&>(appo.policy_loss());
  nn::ParameterSet<float> initial;
  nn::Mlp<float> initial_actor(
      initial, "actor", nn::MlpSpec::tanh_net(Env::observation_size(world.env), {32, 32}, 5));
  copy_values_by_name(loss.target_parameters(), initial);
  appo.train_iteration();  // one update: not yet
  EXPECT_TRUE(same_values(initial, loss.target_parameters()));
  appo.train_iteration();  // two: copied
  EXPECT_FALSE(same_values(initial, loss.target_parameters()));
  const IterationStats stats = appo.train_iteration();
  EXPECT_TRUE(std::isfinite(stats.scalars[scalar_index(appo, "kl")]));
  EXPECT_GE(stats.scalars[scalar_index(appo, "kl")], 0.0);
  const double is_ratio = stats.scalars[scalar_index(appo, "is_ratio_mean")];
  EXPECT_GT(is_ratio, 0.0);
  EXPECT_LE(is_ratio, 2.0);
}

TEST(Appo, KlCoefficientAdaptsWhenTheKlLossIsOn) {
  // With target_update_freq 1 the target equals the policy at every update, so the KL
  // is 0 < kl_target / 2: the coefficient halves after each update.
  test::AsyncTestWorld world(
      Overrides{{"train.deterministic", "true"}, {"appo.use_kl_loss", "true"}});
  const auto appo_learner = make_appo(world.context());
  Impala& appo = *appo_learner;
  const auto& loss = dynamic_cast<const AppoPolicyLoss&>(appo.policy_loss());
  EXPECT_DOUBLE_EQ(loss.kl_coeff(), 1.0);
  appo.train_iteration();
  EXPECT_DOUBLE_EQ(loss.kl_coeff(), 0.5);
  const IterationStats stats = appo.train_iteration();
  EXPECT_DOUBLE_EQ(loss.kl_coeff(), 0.25);
  EXPECT_DOUBLE_EQ(stats.scalars[scalar_index(appo, "kl_coeff")], 0.5);  // the one used

  test::ScratchDir dir;
  {
    auto file = h5::File::create(dir.file("c.h5"));
    appo.save(h5::create_group(file, "checkpoint"));
  }
  const auto restored = make_appo(world.context());
  auto file = h5::File::open_read_only(dir.file("c.h5"));
  restored->load(h5::open_group(file, "checkpoint"));
  const auto& restored_loss = dynamic_cast<const AppoPolicyLoss&>(restored->policy_loss());
  EXPECT_DOUBLE_EQ(restored_loss.kl_coeff(), 0.25);
  EXPECT_TRUE(same_values(loss.target_parameters(), restored_loss.target_parameters()));
}

}  // namespace
}  // namespace uavmarl

namespace uavmarl {
namespace {

TEST(ImpalaKeys, BadValuesExitTwoNamingTheKey) {
  test::ScratchDir dir;
  const struct {
    std::string arguments;
    const char* expected;
  } cases[] = {
      {"train --algo impala --impala.hidden 64,x", "impala.hidden"},
      {"train --algo impala --impala.learner_queue_size 0", "impala.learner_queue_size"},
      {"train --algo appo --appo.clip_param 0", "appo.clip_param"},
      {"train --algo appo --appo.target_update_freq 0", "appo.target_update_freq"},
  };
  for (const auto& c : cases) {
    const auto r = test::run_uavmarl(c.arguments + " --out bad.h5 --quiet", dir.path());
    EXPECT_EQ(r.exit_code, 2) << c.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace uavmarl
