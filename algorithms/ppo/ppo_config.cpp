#include "algorithms/ppo/ppo_config.h"

#include <algorithm>
#include <string>

#include "core/config/value_text.h"

namespace uavmarl {

PpoConfig rllib_ppo_defaults() {
  PpoConfig c;
  c.lr = 5e-5;
  c.lambda = 1.0;
  c.train_batch_size = 4000;
  c.minibatch_size = 128;
  c.num_epochs = 30;
  c.vf_clip_param = 10.0;
  c.entropy_coeff = 0.0;
  return c;
}

namespace {
// " (RLlib: V)" where DEFAULT departs from RLlib's value V.
std::string rllib_note(double value, double rllib) {
  return value == rllib ? "" : " (RLlib: " + config::format_real(rllib) + ")";
}
}  // namespace

void declare_ppo_keys(config::Schema& schema, const std::string& section, const PpoConfig& d,
                      const std::string& hidden_help) {
  using namespace config;
  const PpoConfig r = rllib_ppo_defaults();
  const auto key = [&](const char* name) { return section + "." + name; };
  schema.add(real_key(key("lr"), d.lr, "",
                      "Adam learning rate" + rllib_note(d.lr, r.lr) + "; the paper: 3e-4")
                 .above(0));
  schema.add(real_key(key("gamma"), d.gamma, "", "Discount").in_range(0, 1));
  schema.add(real_key(key("lambda"), d.lambda, "", "GAE lambda" + rllib_note(d.lambda, r.lambda))
                 .in_range(0, 1));
  schema.add(count_key(key("train_batch_size"), d.train_batch_size, "steps",
                       "Steps per iteration, counted as train.count_steps_by" +
                           rllib_note(double(d.train_batch_size), double(r.train_batch_size)))
                 .at_least(1));
  schema.add(integer_key(key("minibatch_size"), d.minibatch_size, "samples",
                         "SGD minibatch" + rllib_note(d.minibatch_size, r.minibatch_size))
                 .at_least(1));
  schema.add(integer_key(key("minibatch_shards"), d.minibatch_shards, "parts",
                         "Parts of each minibatch whose gradients are computed in parallel and "
                         "summed (logical, like train.workers: results depend on it, not on "
                         "--threads; not an RLlib key; ppo and ppo-large, not ppo-lstm)")
                 .at_least(1));
  schema.add(integer_key(key("num_epochs"), d.num_epochs, "epochs",
                         "SGD passes over each batch" + rllib_note(d.num_epochs, r.num_epochs))
                 .at_least(1));
  schema.add(real_key(key("clip_param"), d.clip_param, "", "Surrogate clip epsilon").above(0));
  schema.add(real_key(key("vf_clip_param"), d.vf_clip_param, "",
                      "Squared value error is clamped to [0, vf_clip_param]; 0 = no clamp" +
                          rllib_note(d.vf_clip_param, r.vf_clip_param))
                 .at_least(0));
  schema.add(real_key(key("vf_loss_coeff"), d.vf_loss_coeff, "", "Value loss weight").at_least(0));
  schema.add(real_key(key("entropy_coeff"), d.entropy_coeff, "",
                      "Entropy bonus weight" + rllib_note(d.entropy_coeff, r.entropy_coeff))
                 .at_least(0));
  schema.add(
      real_key(key("kl_coeff"), d.kl_coeff, "", "Initial KL penalty coefficient").at_least(0));
  schema.add(
      real_key(key("kl_target"), d.kl_target, "", "KL target of the coefficient's adaptation")
          .above(0));
  schema.add(real_key(key("grad_clip"), d.grad_clip, "", "Global-norm gradient clip; 0 = none")
                 .at_least(0));
  schema.add(integer_key(key("rollout_fragment_length"), d.rollout_fragment_length, "steps",
                         "Steps per environment per iteration; 0 = batch / environments")
                 .at_least(0));
  schema.add(string_key(key("hidden"), format_hidden_sizes(d.hidden), hidden_help));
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
  declare_ppo_keys(schema, "ppo", PpoConfig{},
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
