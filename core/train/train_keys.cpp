#include "core/train/train_keys.h"

namespace uavmarl {

void declare_train_keys(config::Schema& schema) {
  schema.add(config::string_key("train.algo", "ppo", "Learning algorithm (uavmarl list)")
                 .with_alias("algo"));
  schema.add(config::count_key("train.env_steps", 2'000'000, "steps",
                               "Training budget, counted as train.count_steps_by")
                 .at_least(1));
  schema.add(config::choice_key("train.count_steps_by", "env_steps", {"env_steps", "agent_steps"},
                                "What a step is: one per environment step (RLlib's default) "
                                "or one per UAV action"));
  schema.add(config::integer_key("train.workers", 8, "workers",
                                 "Logical environment runners (the result depends on them, "
                                 "not on --threads)")
                 .at_least(1));
  schema.add(
      config::integer_key("train.envs_per_worker", 2, "environments", "Environments per runner")
          .at_least(1));
  schema.add(config::integer_key("train.checkpoint_every", 10, "iterations",
                                 "Checkpoint interval; a checkpoint is also written at the end")
                 .at_least(1));
  schema.add(config::bool_key("train.deterministic", false,
                              "Asynchronous algorithms run actors and learner in lock-step"));
}

TrainSettings train_settings_from(const config::Config& config) {
  TrainSettings s;
  s.algorithm = config.get_string("train.algo");
  s.budget_steps = config.get_count("train.env_steps");
  s.count_steps_by = config.get_string("train.count_steps_by") == "agent_steps"
                         ? StepCount::kAgentSteps
                         : StepCount::kEnvSteps;
  s.workers = config.get_int("train.workers");
  s.envs_per_worker = config.get_int("train.envs_per_worker");
  s.checkpoint_every = config.get_int("train.checkpoint_every");
  s.deterministic = config.get_bool("train.deterministic");
  return s;
}

}  // namespace uavmarl
