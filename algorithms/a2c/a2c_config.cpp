#include "algorithms/a2c/a2c_config.h"

#include "algorithms/common/hidden_sizes.h"

namespace uavmarl {

void declare_a2c_keys(config::Schema& schema) {
  using namespace config;
  schema.add(real_key("a2c.lr", 1e-4, "", "Adam learning rate").above(0));
  schema.add(real_key("a2c.gamma", 0.99, "", "Discount").in_range(0, 1));
  schema.add(real_key("a2c.lambda", 1.0, "", "GAE lambda").in_range(0, 1));
  schema.add(integer_key("a2c.rollout_fragment_length", 20, "steps",
                         "Steps per environment per gradient step")
                 .at_least(1));
  schema.add(real_key("a2c.entropy_coeff", 0.01, "", "Entropy bonus weight").at_least(0));
  schema.add(real_key("a2c.vf_loss_coeff", 0.5, "", "Value loss weight").at_least(0));
  schema.add(
      real_key("a2c.grad_clip", 40.0, "", "Global-norm gradient clip; 0 = none").at_least(0));
  schema.add(string_key("a2c.hidden", "256,256",
                        "Hidden layer sizes of actor and critic, comma-separated"));
  schema.add(choice_key("a2c.loss_reduction", "sum", {"sum", "mean"},
                        "How the loss terms combine over the batch: summed (RLlib's A3C) or "
                        "averaged"));
}

A2cConfig a2c_config_from(const config::Config& config) {
  A2cConfig c;
  c.lr = config.get_real("a2c.lr");
  c.gamma = config.get_real("a2c.gamma");
  c.lambda = config.get_real("a2c.lambda");
  c.rollout_fragment_length = config.get_int("a2c.rollout_fragment_length");
  c.entropy_coeff = config.get_real("a2c.entropy_coeff");
  c.vf_loss_coeff = config.get_real("a2c.vf_loss_coeff");
  c.grad_clip = config.get_real("a2c.grad_clip");
  c.hidden = parse_hidden_sizes(config.get_string("a2c.hidden"), "a2c.hidden");
  c.loss_reduction = config.get_string("a2c.loss_reduction") == "mean" ? LossReduction::kMean
                                                                       : LossReduction::kSum;
  return c;
}

}  // namespace uavmarl
