// Keys of `uavmarl train` shared by every algorithm (algorithms/README.md, "Shared"): the budget,
// how steps are counted, the logical workers, checkpoints.
#pragma once

#include <cstdint>
#include <string>

#include "core/config/config.h"
#include "core/config/schema.h"

namespace uavmarl {

void declare_train_keys(config::Schema& schema);

enum class StepCount { kEnvSteps, kAgentSteps };

struct TrainSettings {
  std::string algorithm = "ppo";
  int64_t budget_steps = 2'000'000;  // counted as count_steps_by
  StepCount count_steps_by = StepCount::kEnvSteps;
  int workers = 8;
  int envs_per_worker = 2;
  int checkpoint_every = 10;  // iterations
  bool deterministic = false;
  int envs() const { return workers * envs_per_worker; }
};

TrainSettings train_settings_from(const config::Config& config);

}  // namespace uavmarl
