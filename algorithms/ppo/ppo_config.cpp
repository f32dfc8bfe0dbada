#include "algorithms/ppo/ppo_config.h"

#include <sstream>

#include "core/error.h"

namespace uavmarl {

void declare_ppo_keys(config::Schema& schema) {
  using namespace config;
  schema.add(real_key("ppo.lr", 5e-5, "", "Adam learning rate (paper: 3e-4)").above(0));
  schema.add(real_key("ppo.gamma", 0.99, "", "Discount").in_range(0, 1));
  schema.add(real_key("ppo.lambda", 1.0, "", "GAE lambda").in_range(0, 1));
  schema.add(count_key("ppo.train_batch_size", 4000, "steps",
                       "Steps per iteration, counted as train.count_steps_by")
                 .at_least(1));
  schema.add(integer_key("ppo.minibatch_size", 128, "samples", "SGD minibatch").at_least(1));
  schema.add(integer_key("ppo.num_epochs", 30, "epochs", "SGD passes over each batch").at_least(1));
  schema.add(real_key("ppo.clip_param", 0.3, "", "Surrogate clip epsilon").above(0));
  schema.add(real_key("ppo.vf_clip_param", 10.0, "",
                      "Squared value error is clamped to [0, vf_clip_param]")
                 .above(0));
  schema.add(real_key("ppo.vf_loss_coeff", 1.0, "", "Value loss weight").at_least(0));
  schema.add(real_key("ppo.entropy_coeff", 0.0, "", "Entropy bonus weight").at_least(0));
  schema.add(real_key("ppo.kl_coeff", 0.2, "", "Initial KL penalty coefficient").at_least(0));
  schema.add(
      real_key("ppo.kl_target", 0.01, "", "KL target of the coefficient's adaptation").above(0));
  schema.add(real_key("ppo.grad_clip", 0.0, "", "Global-norm gradient clip; 0 = none").at_least(0));
  schema.add(integer_key("ppo.rollout_fragment_length", 0, "steps",
                         "Steps per environment per iteration; 0 = batch / environments")
                 .at_least(0));
  schema.add(string_key("ppo.hidden", "256,256",
                        "Hidden layer sizes of actor and critic, comma-separated (paper: "
                        "512,256,128)"));
}

std::vector<int> parse_hidden_sizes(const std::string& text, const std::string& key) {
  std::vector<int> sizes;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      size_t used = 0;
      const int size = std::stoi(item, &used);
      if (used != item.size() || size < 1) throw std::invalid_argument("size");
      sizes.push_back(size);
    } catch (const std::exception&) {
      throw UsageError(key + ": '" + text +
                       "' is not a list of layer sizes; allowed: "
                       "positive integers separated by commas, e.g. 512,256,128");
    }
  }
  if (sizes.empty()) throw UsageError(key + ": needs at least one hidden layer size");
  return sizes;
}

PpoConfig ppo_config_from(const config::Config& config) {
  PpoConfig c;
  c.lr = config.get_real("ppo.lr");
  c.gamma = config.get_real("ppo.gamma");
  c.lambda = config.get_real("ppo.lambda");
  c.train_batch_size = config.get_count("ppo.train_batch_size");
  c.minibatch_size = config.get_int("ppo.minibatch_size");
  c.num_epochs = config.get_int("ppo.num_epochs");
  c.clip_param = config.get_real("ppo.clip_param");
  c.vf_clip_param = config.get_real("ppo.vf_clip_param");
  c.vf_loss_coeff = config.get_real("ppo.vf_loss_coeff");
  c.entropy_coeff = config.get_real("ppo.entropy_coeff");
  c.kl_coeff = config.get_real("ppo.kl_coeff");
  c.kl_target = config.get_real("ppo.kl_target");
  c.grad_clip = config.get_real("ppo.grad_clip");
  c.rollout_fragment_length = config.get_int("ppo.rollout_fragment_length");
  c.hidden = parse_hidden_sizes(config.get_string("ppo.hidden"), "ppo.hidden");
  return c;
}

}  // namespace uavmarl
