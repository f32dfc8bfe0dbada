// The built-in algorithms are registered under the names the spec gives them, `uavmarl
// list` shows them, and their keys default to the values of algorithms/README.md (RLlib's).
#include <gtest/gtest.h>

#include "algorithms/a2c/a2c_config.h"
#include "algorithms/ppo/ppo_config.h"
#include "algorithms/register_builtin.h"
#include "core/config/presets.h"
#include "core/env/env_keys.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

config::Config builtin_defaults() {
  Registry registry;
  register_builtin_algorithms(registry);
  config::Schema schema;
  declare_env_keys(schema);
  for (const AlgorithmEntry* entry : registry.algorithms()) entry->declare_keys(schema);
  return config::Config(schema);
}

TEST(BuiltinAlgorithms, AreRegisteredAndListed) {
  Registry registry;
  register_builtin_algorithms(registry);
  for (const char* name : {"ppo", "ppo-large", "a2c"}) EXPECT_TRUE(registry.has_algorithm(name));
  const auto list = test::run_uavmarl("list");
  ASSERT_EQ(list.exit_code, 0) << list.output;
  for (const char* line : {"\n  ppo ", "\n  ppo-large ", "\n  a2c "})
    EXPECT_NE(list.output.find(line), std::string::npos) << line << "\n" << list.output;
}

TEST(BuiltinAlgorithms, PpoLargeTakesPposDefaultsWithItsOwnTrunkAndValueNormalisation) {
  const config::Config config = builtin_defaults();
  const PpoConfig ppo = ppo_config_from(config, "ppo");
  const PpoConfig large = ppo_config_from(config, "ppo_large");
  EXPECT_EQ(ppo.hidden, (std::vector<int>{256, 256}));
  EXPECT_EQ(large.hidden, (std::vector<int>{512, 512, 256}));
  EXPECT_EQ(large.lr, ppo.lr);
  EXPECT_EQ(large.train_batch_size, ppo.train_batch_size);
  EXPECT_EQ(large.minibatch_size, ppo.minibatch_size);
  EXPECT_EQ(large.num_epochs, ppo.num_epochs);
  EXPECT_EQ(large.clip_param, ppo.clip_param);
  EXPECT_EQ(large.vf_clip_param, ppo.vf_clip_param);
  EXPECT_EQ(large.vf_loss_coeff, ppo.vf_loss_coeff);
  EXPECT_EQ(large.lambda, ppo.lambda);
  EXPECT_EQ(large.entropy_coeff, ppo.entropy_coeff);
  EXPECT_TRUE(config.get_bool("ppo_large.vf_normalize"));
  EXPECT_FALSE(config.get_bool("ppo.vf_normalize"));
  // The preset restores RLlib's values, value normalisation off.
  config::Config preset = builtin_defaults();
  config::apply_preset(preset, "rllib-defaults");
  const PpoConfig literal = ppo_config_from(preset, "ppo_large");
  const PpoConfig rllib = rllib_ppo_defaults();
  EXPECT_EQ(literal.lr, rllib.lr);
  EXPECT_EQ(literal.num_epochs, rllib.num_epochs);
  EXPECT_EQ(literal.minibatch_size, rllib.minibatch_size);
  EXPECT_EQ(literal.vf_clip_param, rllib.vf_clip_param);
  EXPECT_FALSE(preset.get_bool("ppo_large.vf_normalize"));
}

TEST(BuiltinAlgorithms, PpoDepartsFromRllibWhereTheAblationSaid) {
  const PpoConfig ppo = ppo_config_from(builtin_defaults(), "ppo");
  EXPECT_EQ(ppo.lr, 3e-4);
  EXPECT_EQ(ppo.lambda, 0.95);
  EXPECT_EQ(ppo.train_batch_size, 16000);
  EXPECT_EQ(ppo.minibatch_size, 512);
  EXPECT_EQ(ppo.num_epochs, 5);
  EXPECT_EQ(ppo.vf_clip_param, 0.0);
  EXPECT_EQ(ppo.entropy_coeff, 0.01);
  EXPECT_EQ(ppo.clip_param, 0.3);
  EXPECT_EQ(ppo.kl_coeff, 0.2);
  // The preset restores RLlib's values.
  config::Config preset = builtin_defaults();
  config::apply_preset(preset, "rllib-defaults");
  const PpoConfig literal = ppo_config_from(preset, "ppo");
  const PpoConfig rllib = rllib_ppo_defaults();
  EXPECT_EQ(literal.lr, rllib.lr);
  EXPECT_EQ(literal.lambda, rllib.lambda);
  EXPECT_EQ(literal.train_batch_size, rllib.train_batch_size);
  EXPECT_EQ(literal.minibatch_size, rllib.minibatch_size);
  EXPECT_EQ(literal.num_epochs, rllib.num_epochs);
  EXPECT_EQ(literal.vf_clip_param, rllib.vf_clip_param);
  EXPECT_EQ(literal.entropy_coeff, rllib.entropy_coeff);
  EXPECT_EQ(preset.get_string("reward.shaping"), "table");
}

TEST(BuiltinAlgorithms, A2cDefaultsAreRllibs) {
  const A2cConfig a2c = a2c_config_from(builtin_defaults());
  EXPECT_EQ(a2c.lr, 1e-4);
  EXPECT_EQ(a2c.gamma, 0.99);
  EXPECT_EQ(a2c.lambda, 1.0);
  EXPECT_EQ(a2c.rollout_fragment_length, 20);
  EXPECT_EQ(a2c.entropy_coeff, 0.01);
  EXPECT_EQ(a2c.vf_loss_coeff, 0.5);
  EXPECT_EQ(a2c.grad_clip, 40.0);
  EXPECT_EQ(a2c.hidden, (std::vector<int>{256, 256}));
  EXPECT_EQ(a2c.loss_reduction, LossReduction::kSum);
}

}  // namespace
}  // namespace uavmarl
