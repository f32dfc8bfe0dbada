#include "core/train/train_keys.h"

#include "core/config/field_binding.h"

namespace uavmarl {
namespace {

const config::FieldBindings<TrainSettings>& train_bindings() {
  using namespace config;
  static const FieldBindings<TrainSettings> b = [] {
    FieldBindings<TrainSettings> b;
    b.bind(string_field("algo", "Learning algorithm (uavmarl list)").with_alias("algo"),
           &TrainSettings::algorithm);
    b.bind(count_field("env_steps", "steps", "Training budget, counted as train.count_steps_by")
               .at_least(1),
           &TrainSettings::budget_steps);
    b.bind(choice_field("count_steps_by", {"env_steps", "agent_steps"},
                        "What a step is: one per environment step (RLlib's default) "
                        "or one per UAV action"),
           &TrainSettings::count_steps_by,
           ChoiceCodec<StepCount>{
               {{StepCount::kEnvSteps, "env_steps"}, {StepCount::kAgentSteps, "agent_steps"}}});
    b.bind(integer_field("workers", "workers",
                         "Logical environment runners (the result depends on them, "
                         "not on --threads)")
               .at_least(1),
           &TrainSettings::workers);
    b.bind(integer_field("envs_per_worker", "environments", "Environments per runner").at_least(1),
           &TrainSettings::envs_per_worker);
    b.bind(integer_field("checkpoint_every", "iterations",
                         "Checkpoint interval; a checkpoint is also written at the end")
               .at_least(1),
           &TrainSettings::checkpoint_every);
    b.bind(
        bool_field("deterministic", "Asynchronous algorithms run actors and learner in lock-step"),
        &TrainSettings::deterministic);
    return b;
  }();
  return b;
}

}  // namespace

void declare_train_keys(config::Schema& schema) {
  train_bindings().declare(schema, "train", TrainSettings{});
}

TrainSettings train_settings_from(const config::Config& config) {
  return train_bindings().read(config, "train");
}

}  // namespace uavmarl
