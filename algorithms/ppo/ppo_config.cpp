#include "algorithms/ppo/ppo_config.h"

#include <algorithm>

namespace uavmarl {

void declare_ppo_keys(config::Schema& schema, const std::string& section,
                      const std::string& hidden_default, const std::string& hidden_help) {
  using namespace config;
  const auto key = [&](const char* name) { return section + "." + name; };
  schema.add(real_key(key("lr"), 5e-5, "", "Adam learning rate (paper: 3e-4)").above(0));
  schema.add(real_key(key("gamma"), 0.99, "", "Discount").in_range(0, 1));
  schema.add(real_key(key("lambda"), 1.0, "", "GAE lambda").in_range(0, 1));
  schema.add(count_key(key("train_batch_size"), 4000, "steps",
                       "Steps per iteration, counted as train.count_steps_by")
                 .at_least(1));
  schema.add(integer_key(key("minibatch_size"), 128, "samples", "SGD minibatch").at_least(1));
  schema.add(integer_key(key("minibatch_shards"), 2, "parts",
                         "Parts of each minibatch whose gradients are computed in parallel and "
                         "summed (logical, like train.workers: results depend on it, not on "
                         "--threads; not an RLlib key; ppo and ppo-large, not ppo-lstm)")
                 .at_least(1));
  schema.add(
      integer_key(key("num_epochs"), 30, "epochs", "SGD passes over each batch").at_least(1));
  schema.add(real_key(key("clip_param"), 0.3, "", "Surrogate clip epsilon").above(0));
  schema.add(real_key(key("vf_clip_param"), 10.0, "",
                      "Squared value error is clamped to [0, vf_clip_param]")
                 .above(0));
  schema.add(real_key(key("vf_loss_coeff"), 1.0, "", "Value loss weight").at_least(0));
  schema.add(real_key(key("entropy_coeff"), 0.0, "", "Entropy bonus weight").at_least(0));
  schema.add(real_key(key("kl_coeff"), 0.2, "", "Initial KL penalty coefficient").at_least(0));
  schema.add(
      real_key(key("kl_target"), 0.01, "", "KL target of the coefficient's adaptation").above(0));
  schema.add(
      real_key(key("grad_clip"), 0.0, "", "Global-norm gradient clip; 0 = none").at_least(0));
  schema.add(integer_key(key("rollout_fragment_length"), 0, "steps",
                         "Steps per environment per iteration; 0 = batch / environments")
                 .at_least(0));
  schema.add(string_key(key("hidden"), hidden_default, hidden_help));
}

PpoConfig ppo_config_from(const config::Config& config, const std::string& section) {
  const auto key = [&](const char* name) { return section + "." + name; };
  PpoConfig c;
  c.lr = config.get_real(key("lr"));
  c.gamma = config.get_real(key("gamma"));
  c.lambda = config.get_real(key("lambda"));
  c.train_batch_size = config.get_count(key("train_batch_size"));
  c.minibatch_size = config.get_int(key("minibatch_size"));
  c.minibatch_shards = config.get_int(key("minibatch_shards"));
  c.num_epochs = config.get_int(key("num_epochs"));
  c.clip_param = config.get_real(key("clip_param"));
  c.vf_clip_param = config.get_real(key("vf_clip_param"));
  c.vf_loss_coeff = config.get_real(key("vf_loss_coeff"));
  c.entropy_coeff = config.get_real(key("entropy_coeff"));
  c.kl_coeff = config.get_real(key("kl_coeff"));
  c.kl_target = config.get_real(key("kl_target"));
  c.grad_clip = config.get_real(key("grad_clip"));
  c.rollout_fragment_length = config.get_int(key("rollout_fragment_length"));
  c.hidden = parse_hidden_sizes(config.get_string(key("hidden")), key("hidden"));
  return c;
}

void declare_ppo_keys(config::Schema& schema) {
  declare_ppo_keys(schema, "ppo", "256,256",
                   "Hidden layer sizes of actor and critic, comma-separated (paper: "
                   "512,256,128)");
}

PpoConfig ppo_config_from(const config::Config& config) { return ppo_config_from(config, "ppo"); }

int ppo_fragment_length(const PpoConfig& c, const TrainSettings& t, int fleet_size) {
  if (c.rollout_fragment_length > 0) return c.rollout_fragment_length;
  const int64_t per_env = t.count_steps_by == StepCount::kEnvSteps
                              ? c.train_batch_size / t.envs()
                              : c.train_batch_size / (static_cast<int64_t>(t.envs()) * fleet_size);
  return static_cast<int>(std::max<int64_t>(1, per_env));
}

}  // namespace uavmarl
