#include "algorithms/a2c/a2c_config.h"

#include "core/config/field_binding.h"

#include "core/nn/hidden_sizes.h"

namespace uavmarl {

namespace {

const config::FieldBindings<A2cConfig>& a2c_bindings() {
  using namespace config;
  static const FieldBindings<A2cConfig> b = [] {
    FieldBindings<A2cConfig> b;
    b.bind(real_field("lr", "", "Adam learning rate").above(0), &A2cConfig::lr);
    b.bind(real_field("gamma", "", "Discount").in_range(0, 1), &A2cConfig::gamma);
    b.bind(real_field("lambda", "", "GAE lambda").in_range(0, 1), &A2cConfig::lambda);
    b.bind(
        integer_field("rollout_fragment_length", "steps", "Steps per environment per gradient step")
            .at_least(1),
        &A2cConfig::rollout_fragment_length);
    b.bind(real_field("entropy_coeff", "", "Entropy bonus weight").at_least(0),
           &A2cConfig::entropy_coeff);
    b.bind(real_field("vf_loss_coeff", "", "Value loss weight").at_least(0),
           &A2cConfig::vf_loss_coeff);
    b.bind(real_field("grad_clip", "", "Global-norm gradient clip; 0 = none").at_least(0),
           &A2cConfig::grad_clip);
    b.bind(string_field("hidden", "Hidden layer sizes of actor and critic, comma-separated"),
           &A2cConfig::hidden, HiddenSizesCodec{});
    b.bind(
        choice_field("loss_reduction", {"sum", "mean"},
                     "How the loss terms combine over the batch: summed (RLlib's A3C) or "
                     "averaged"),
        &A2cConfig::loss_reduction,
        ChoiceCodec<LossReduction>{{{LossReduction::kSum, "sum"}, {LossReduction::kMean, "mean"}}});
    return b;
  }();
  return b;
}

}  // namespace

void declare_a2c_keys(config::Schema& schema) {
  a2c_bindings().declare(schema, "a2c", A2cConfig{});
}

A2cConfig a2c_config_from(const config::Config& config) {
  return a2c_bindings().read(config, "a2c");
}

}  // namespace uavmarl
