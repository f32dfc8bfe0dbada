#include "core/config/run_keys.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/config/presets.h"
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

// The default name carries what makes another world (issue 23: `eval --preset paper-table`
// and `eval --scenario ghent.csv` once wrote over the name of a plain `eval`), and it is a
// function of the configuration: the same values however they were given.
TEST(RunKeys, DefaultOutputPathNamesTheWorldWhenItIsNotTheDefault) {
  const Schema schema = run_schema();
  Config plain(schema);
  plain.set("fleet.size", "8", kCommandLineOrigin);  // set, but to its default
  EXPECT_EQ(world_name_suffix(plain), "");
  EXPECT_EQ(output_path(plain, "greedy"), "results/default/greedy-n8-l0.2-s0.h5");

  Config preset(schema);
  apply_preset(preset, "paper-table");
  const std::string preset_path = output_path(preset, "greedy");
  EXPECT_TRUE(preset_path.starts_with("results/default/greedy-n8-l0.2-s0-w")) << preset_path;
  EXPECT_EQ(preset_path.size(), std::string("results/default/greedy-n8-l0.2-s0-w").size() + 8 + 3)
      << preset_path;
  // The preset's values set one by one name the same world.
  Config same(schema);
  for (const KeySpec& spec : schema.keys()) {
    if (!preset.is_default(spec.name)) {
      same.set(spec.name, preset.get_text(spec.name), kCommandLineOrigin);
    }
  }
  EXPECT_EQ(output_path(same, "greedy"), preset_path);

  Config deadline(schema);
  deadline.set("tasks.deadline_standard", "70", kCommandLineOrigin);
  EXPECT_NE(output_path(deadline, "greedy"), preset_path);
  EXPECT_NE(output_path(deadline, "greedy"), output_path(plain, "greedy"));

  Config city(schema);
  city.set("scenario.file", "experiments/scenarios/ghent city.csv", kCommandLineOrigin);
  const std::string city_path = output_path(city, "greedy");
  EXPECT_TRUE(city_path.starts_with("results/default/greedy-n8-l0.2-s0-ghent_city-w")) << city_path;

  // Run keys (threads, quiet, where results go) never change the name.
  Config run = plain;
  run.set("run.threads", "2", kCommandLineOrigin);
  run.set("eval.episodes", "7", kCommandLineOrigin);
  EXPECT_EQ(output_path(run, "greedy"), output_path(plain, "greedy"));
}

TEST(RunKeys, TheWorldSectionsAreTheEnvironmentsKeySections) {
  Schema env;
  declare_env_keys(env);
  const auto sections = env.sections();
  EXPECT_EQ(std::set<std::string>(sections.begin(), sections.end()),
            std::set<std::string>(kWorldSections.begin(), kWorldSections.end()));
  for (const auto& name : env.key_names()) EXPECT_TRUE(is_world_key(name)) << name;
  EXPECT_FALSE(is_world_key("run.seed"));
  EXPECT_FALSE(is_world_key("ppo.lr"));
}

}  // namespace
}  // namespace uavmarl::config
