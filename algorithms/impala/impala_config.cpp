#include "algorithms/impala/impala_config.h"

#include "core/config/field_binding.h"

#include "algorithms/ppo/ppo_config.h"  // parse_hidden_sizes

namespace uavmarl {

namespace {

const config::FieldBindings<ImpalaConfig>& impala_bindings() {
  using namespace config;
  static const FieldBindings<ImpalaConfig> b = [] {
    FieldBindings<ImpalaConfig> b;
    b.bind(real_field("lr", "", "Adam learning rate").above(0), &ImpalaConfig::lr);
    b.bind(real_field("gamma", "", "Discount").in_range(0, 1), &ImpalaConfig::gamma);
    b.bind(integer_field("rollout_fragment_length", "steps",
                         "Steps per environment in one actor's fragment")
               .at_least(1),
           &ImpalaConfig::rollout_fragment_length);
    b.bind(count_field("train_batch_size", "steps",
                       "Steps per learner update, counted as train.count_steps_by; the "
                       "learner takes whole fragments until it has at least this many")
               .at_least(1),
           &ImpalaConfig::train_batch_size);
    b.bind(integer_field("num_epochs", "epochs", "Passes over each batch, one gradient step each")
               .at_least(1),
           &ImpalaConfig::num_epochs);
    b.bind(real_field("entropy_coeff", "", "Entropy bonus weight").at_least(0),
           &ImpalaConfig::entropy_coeff);
    b.bind(real_field("vf_loss_coeff", "", "Value loss weight").at_least(0),
           &ImpalaConfig::vf_loss_coeff);
    b.bind(real_field("grad_clip", "", "Global-norm gradient clip; 0 = none").at_least(0),
           &ImpalaConfig::grad_clip);
    b.bind(integer_field("learner_queue_size", "fragments",
                         "Fragments the learner queue holds before actors wait")
               .at_least(1),
           &ImpalaConfig::learner_queue_size);
    b.bind(integer_field("broadcast_interval", "updates",
                         "Learner updates between weight broadcasts to the actors")
               .at_least(1),
           &ImpalaConfig::broadcast_interval);
    b.bind(string_field("hidden", "Hidden layer sizes of actor and critic, comma-separated"),
           &ImpalaConfig::hidden, HiddenSizesCodec{});
    return b;
  }();
  return b;
}

}  // namespace

void declare_impala_keys(config::Schema& schema, const std::string& prefix) {
  impala_bindings().declare(schema, prefix, ImpalaConfig{});
}

ImpalaConfig impala_config_from(const config::Config& config, const std::string& prefix) {
  return impala_bindings().read(config, prefix);
}

}  // namespace uavmarl
