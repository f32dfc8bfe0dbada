// The contract every registered algorithm and policy keeps, checked over the whole registry
// (built-in algorithms and the default plug-ins), so a new plug-in is covered the moment it
// registers: an algorithm builds with its defaults, runs two updates with finite losses,
// saves and restores into a fresh instance that then continues bit for bit, and repeats
// itself with the same seed; every policy plays full episodes at several fleet sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "cli/registry_setup.h"
#include "core/config/ini_source.h"
#include "core/env/env_keys.h"
#include "core/eval/evaluator.h"
#include "core/exec/threads.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/train/checkpoint_file.h"
#include "tests/support/builtin_registry.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

const Registry& registry() { return test::builtin_registry(); }

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const AlgorithmEntry* entry : registry().algorithms()) names.push_back(entry->name);
  return names;
}

std::vector<std::string> policy_names() {
  std::vector<std::string> names;
  for (const PolicyEntry* entry : registry().policies()) names.push_back(entry->name);
  return names;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

// Every key at its default, then TEXT (INI) on top.
config::Config make_config(const std::string& ini_text) {
  config::Config config(cli::run_schema(registry()));
  config::apply_ini_text(config, ini_text, "conformance");
  return config;
}

// The tiny world with small batches and networks, for whichever of these keys the
// algorithm declares in its key section.
config::Config small_config(const std::string& algorithm) {
  config::Config config = make_config(
      "[grid]\nwidth = 10\nheight = 10\n[scenario]\ndepots = 1\nclinics = 2\n"
      "[fleet]\nsize = 2\n[mission]\nmax_steps = 40\ntasks_to_complete = 5\n"
      "[train]\nworkers = 2\nenvs_per_worker = 1\ndeterministic = true\n");
  config.set("scenario.file",
             std::string(UAVMARL_SOURCE_DIR) + "/tests/algorithms/data/tiny_scenario.csv",
             "conformance");
  config.set("train.algo", algorithm, "conformance");
  const std::string section = registry().algorithm(algorithm).key_section;
  const std::pair<const char*, const char*> small[] = {
      {"train_batch_size", "100"}, {"minibatch_size", "25"}, {"num_epochs", "2"},
      {"hidden", "16,16"},         {"cell_size", "8"},       {"rollout_fragment_length", "25"}};
  for (const auto& [key, value] : small) {
    const std::string name = section + "." + key;
    for (const auto& spec : config.schema().keys()) {
      if (spec.name == name) config.set(name, value, "conformance");
    }
  }
  return config;
}

std::unique_ptr<Algorithm> make(const config::Config& config, uint64_t seed) {
  const EnvConfig env = env_config_from(config);
  const AlgorithmEntry& entry = registry().algorithm(config.get_string("train.algo"));
  return entry.make(TrainContext{config, env, Scenario::load(env), seed});
}

// Wall-clock scalars (algorithm.h: names ending in _fraction or _s) are not part of a run's
// bits.
bool is_timing(const std::string& name) {
  return name.ends_with("_fraction") || name.ends_with("_s");
}

void expect_same_bits(const IterationStats& a, const IterationStats& b,
                      const std::vector<std::string>& names, const std::string& what) {
  ASSERT_EQ(a.scalars.size(), b.scalars.size()) << what;
  for (size_t i = 0; i < a.scalars.size(); ++i) {
    if (is_timing(names[i])) continue;
    EXPECT_EQ(std::memcmp(&a.scalars[i], &b.scalars[i], sizeof(double)), 0)
        << what << ": scalar " << i << " " << a.scalars[i] << " vs " << b.scalars[i];
  }
  EXPECT_EQ(a.env_steps, b.env_steps) << what;
  EXPECT_EQ(a.agent_steps, b.agent_steps) << what;
  ASSERT_EQ(a.episodes.size(), b.episodes.size()) << what;
  for (size_t e = 0; e < a.episodes.size(); ++e) {
    EXPECT_EQ(a.episodes[e].episode_return, b.episodes[e].episode_return)
        << what << " episode " << e;
  }
}

class AlgorithmConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(AlgorithmConformance, BuildsWithItsDefaultsAndNamesItsCurveColumns) {
  config::Config config = make_config("");
  config.set("train.algo", GetParam(), "conformance");
  const auto algorithm = make(config, 0);
  const auto names = algorithm->scalar_names();
  const std::vector<std::string> first = {"policy_loss", "value_loss", "entropy", "kl",
                                          "learning_rate"};
  ASSERT_GE(names.size(), first.size());
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 5), first);
  EXPECT_NE(algorithm->make_policy(false), nullptr);
}

TEST_P(AlgorithmConformance, TwoUpdatesWithFiniteLosses) {
  const auto algorithm = make(small_config(GetParam()), 1);
  for (int update = 0; update < 2; ++update) {
    const IterationStats stats = run_with_threads(2, [&] { return algorithm->train_iteration(); });
    EXPECT_GT(stats.agent_steps, 0);
    ASSERT_EQ(stats.scalars.size(), algorithm->scalar_names().size());
    for (int i = 0; i < 3; ++i) {  // policy_loss, value_loss, entropy
      EXPECT_TRUE(std::isfinite(stats.scalars[i])) << algorithm->scalar_names()[i];
    }
  }
}

TEST_P(AlgorithmConformance, SavedAndRestoredItContinuesBitForBit) {
  const config::Config config = small_config(GetParam());
  const auto original = make(config, 2);
  for (int update = 0; update < 2; ++update) original->train_iteration();
  test::ScratchDir dir;
  {
    h5::File file = h5::File::create(dir.file("state.h5"));
    TrainProgress progress;
    write_checkpoint_group(h5::create_group(file, "train/checkpoint"), *original, progress);
  }
  const auto restored = make(config, 2);  // fresh: its progress must come from the file
  {
    h5::File file = h5::File::open_read_only(dir.file("state.h5"));
    TrainProgress progress;
    read_checkpoint_group(h5::open_group(file, "train/checkpoint"), *restored, progress);
  }
  for (int update = 0; update < 2; ++update) {
    const IterationStats a = run_with_threads(1, [&] { return original->train_iteration(); });
    const IterationStats b = run_with_threads(2, [&] { return restored->train_iteration(); });
    expect_same_bits(a, b, original->scalar_names(), "update " + std::to_string(update + 3));
  }
}

TEST_P(AlgorithmConformance, SameSeedSameUpdates) {
  const config::Config config = small_config(GetParam());
  const auto a = make(config, 3);
  const auto b = make(config, 3);
  for (int update = 0; update < 2; ++update) {
    const IterationStats x = run_with_threads(1, [&] { return a->train_iteration(); });
    const IterationStats y = run_with_threads(2, [&] { return b->train_iteration(); });
    expect_same_bits(x, y, a->scalar_names(), "update " + std::to_string(update + 1));
  }
}

TEST_P(AlgorithmConformance, ItsPolicyPlaysFullEpisodes) {
  const config::Config config = small_config(GetParam());
  const auto algorithm = make(config, 4);
  algorithm->train_iteration();
  const EnvConfig env = env_config_from(config);
  EvaluationOptions options;
  options.episodes = 4;
  for (const bool stochastic : {false, true}) {
    options.stochastic = stochastic;
    const EvaluationResult result = evaluate(
        env, Scenario::load(env),
        [&](const PolicyContext& c) { return algorithm->make_policy(c.stochastic); }, options);
    ASSERT_EQ(result.episodes.size(), 4u);
    for (const auto& m : result.episodes) {
      EXPECT_TRUE(m.terminated || m.truncated);
      EXPECT_LE(m.steps, env.max_steps);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, AlgorithmConformance, ::testing::ValuesIn(algorithm_names()),
                         test_name);

class PolicyConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(PolicyConformance, PlaysFullEpisodesAtSeveralFleetSizes) {
  for (const int fleet : {1, 4, 8, 16}) {
    config::Config config = make_config("[mission]\nmax_steps = 120\n");
    config.set("fleet.size", std::to_string(fleet), "conformance");
    const EnvConfig env = env_config_from(config);
    EvaluationOptions options;
    options.episodes = 3;
    const EvaluationResult result = run_with_threads(2, [&] {
      return evaluate(env, Scenario::load(env), registry().policy(GetParam()).make, options);
    });
    ASSERT_EQ(result.episodes.size(), 3u) << "N = " << fleet;
    for (const auto& m : result.episodes) {
      EXPECT_TRUE(m.terminated || m.truncated) << "N = " << fleet;
      EXPECT_LE(m.steps, env.max_steps) << "N = " << fleet;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, PolicyConformance, ::testing::ValuesIn(policy_names()),
                         test_name);

}  // namespace
}  // namespace uavmarl
