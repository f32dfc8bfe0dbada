#include "core/config/run_keys.h"

#include <gtest/gtest.h>

#include "core/env/env_keys.h"
#include "core/error.h"

namespace uavmarl::config {
namespace {

Schema run_schema() {
  Schema schema;
  declare_run_keys(schema);
  declare_env_keys(schema);
  return schema;
}

TEST(RunKeys, DefaultsAndAliases) {
  const Schema schema = run_schema();
  const Config config(schema);
  const RunSettings run = run_settings_from(config);
  EXPECT_EQ(run.seed, 0);
  EXPECT_EQ(run.threads, 0);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.experiment, "default");
  EXPECT_EQ(run.log_every_s, 10.0);
  EXPECT_FALSE(run.quiet);
  const EvalSettings eval = eval_settings_from(config);
  EXPECT_EQ(eval.episodes, 100);
  EXPECT_EQ(eval.record_episodes, 0);
  EXPECT_EQ(eval.policy, "greedy");
  EXPECT_FALSE(eval.stochastic);
  for (const char* alias :
       {"seed", "threads", "out", "episodes", "record", "policy", "quiet", "log-every"}) {
    EXPECT_NE(schema.find_alias(alias), nullptr) << alias;
  }
  EXPECT_EQ(schema.find("run.log_every")->unit, "s");
}

TEST(RunKeys, Validation) {
  Config config(run_schema());
  EXPECT_THROW(config.set("run.seed", "-1", kCommandLineOrigin), UsageError);
  EXPECT_THROW(config.set("run.threads", "-2", kCommandLineOrigin), UsageError);
  EXPECT_THROW(config.set("eval.episodes", "0", kCommandLineOrigin), UsageError);
  EXPECT_THROW(config.set("eval.record", "-1", kCommandLineOrigin), UsageError);
  EXPECT_THROW(config.set("run.log_every", "0", kCommandLineOrigin), UsageError);
  config.set("eval.episodes", "1k", kCommandLineOrigin);
  EXPECT_EQ(eval_settings_from(config).episodes, 1000);
}

TEST(RunKeys, DefaultOutputPathNamesAlgorithmFleetArrivalAndSeed) {
  Config config(run_schema());
  EXPECT_EQ(output_path(config, "ppo"), "results/default/ppo-n8-l0.2-s0.h5");
  config.set("run.experiment", "fleet_sweep", kCommandLineOrigin);
  config.set("fleet.size", "12", kCommandLineOrigin);
  config.set("tasks.arrival_rate", "0.3", kCommandLineOrigin);
  config.set("run.seed", "4", kCommandLineOrigin);
  EXPECT_EQ(output_path(config, "a2c"), "results/fleet_sweep/a2c-n12-l0.3-s4.h5");
  config.set("run.out", "x.h5", kCommandLineOrigin);
  EXPECT_EQ(output_path(config, "a2c"), "x.h5");
}

}  // namespace
}  // namespace uavmarl::config
