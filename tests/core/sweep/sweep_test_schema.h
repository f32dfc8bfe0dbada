// The keys and registry the sweep unit tests share: every run, train and environment key
// plus the sweep lists, and a registry naming one algorithm and two heuristics (the
// tests enumerate cells, they never run one).
#pragma once

#include "core/config/config.h"
#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/registry.h"
#include "core/sweep/sweep_keys.h"
#include "core/train/train_keys.h"

namespace uavmarl::sweep::testing {

inline config::Schema sweep_schema() {
  config::Schema schema;
  config::declare_run_keys(schema);
  declare_train_keys(schema);
  declare_env_keys(schema);
  schema.add(config::real_key("ppo.lr", 5e-5, "", "Learning rate").above(0));
  schema.add(config::string_key("ppo.hidden", "256,256", "Hidden layer sizes"));
  declare_sweep_keys(schema);
  return sweep_command_schema(schema);
}

inline Registry& sweep_registry() {
  static Registry registry = [] {
    Registry r;
    r.add_algorithm({.name = "ppo", .description = "PPO", .key_section = "ppo"});
    r.add_policy({.name = "greedy", .description = "greedy"});
    r.add_policy({.name = "random", .description = "random"});
    return r;
  }();
  return registry;
}

}  // namespace uavmarl::sweep::testing
