// The tiny world of the learning tests (tests/algorithms/data/tiny.ini) as a TrainContext
// for building IMPALA or APPO directly, with any keys overridden.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/appo/appo_config.h"
#include "algorithms/impala/impala_config.h"
#include "core/algorithm.h"
#include "core/config/config.h"
#include "core/env/env_keys.h"
#include "core/train/train_keys.h"

namespace uavmarl::test {

struct AsyncTestWorld {
  explicit AsyncTestWorld(const std::vector<std::pair<std::string, std::string>>& overrides = {},
                          uint64_t seed = 5)
      : config(schema()), seed_(seed) {
    const std::vector<std::pair<std::string, std::string>> tiny = {
        {"grid.width", "10"},
        {"grid.height", "10"},
        {"scenario.center_lat", "50.85"},
        {"scenario.center_lon", "4.35"},
        {"scenario.depots", "1"},
        {"scenario.clinics", "2"},
        {"scenario.file",
         std::string(UAVMARL_SOURCE_DIR) + "/tests/algorithms/data/tiny_scenario.csv"},
        {"fleet.size", "2"},
        {"mission.max_steps", "100"},
        {"mission.tasks_to_complete", "5"},
        {"train.workers", "4"},
        {"impala.hidden", "32,32"},
        {"appo.hidden", "32,32"},
    };
    for (const auto& [key, value] : tiny) config.set(key, value, "test");
    for (const auto& [key, value] : overrides) config.set(key, value, "test");
    env = env_config_from(config);
    scenario = Scenario::load(env);
  }

  TrainContext context() const { return TrainContext{config, env, scenario, seed_}; }

  static config::Schema schema() {
    config::Schema s;
    declare_env_keys(s);
    declare_train_keys(s);
    declare_impala_keys(s, "impala");
    declare_appo_keys(s);
    return s;
  }

  config::Config config;
  EnvConfig env;
  std::shared_ptr<const Scenario> scenario;

 private:
  uint64_t seed_;
};

}  // namespace uavmarl::test
