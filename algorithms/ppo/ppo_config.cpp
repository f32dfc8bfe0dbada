#include "algorithms/ppo/ppo_config.h"

#include <algorithm>
#include <string>

#include "core/config/field_binding.h"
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

namespace {

// Every PPO key of a variant whose defaults are D (the help names RLlib's value where D
// departs from it); HIDDEN_HELP describes its network.
config::FieldBindings<PpoConfig> ppo_bindings(const PpoConfig& d, const std::string& hidden_help) {
  using namespace config;
  const PpoConfig r = rllib_ppo_defaults();
  FieldBindings<PpoConfig> b;
  b.bind(real_field("lr", "", "Adam learning rate" + rllib_note(d.lr, r.lr) + "; the paper: 3e-4")
             .above(0),
         &PpoConfig::lr);
  b.bind(real_field("gamma", "", "Discount").in_range(0, 1), &PpoConfig::gamma);
  b.bind(real_field("lambda", "", "GAE lambda" + rllib_note(d.lambda, r.lambda)).in_range(0, 1),
         &PpoConfig::lambda);
  b.bind(count_field("train_batch_size", "steps",
                     "Steps per iteration, counted as train.count_steps_by" +
                         rllib_note(double(d.train_batch_size), double(r.train_batch_size)))
             .at_least(1),
         &PpoConfig::train_batch_size);
  b.bind(integer_field("minibatch_size", "samples",
                       "SGD minibatch" + rllib_note(d.minibatch_size, r.minibatch_size))
             .at_least(1),
         &PpoConfig::minibatch_size);
  b.bind(integer_field("minibatch_shards", "parts",
                       "Parts of each minibatch whose gradients are computed in parallel and "
                       "summed (logical, like train.workers: results depend on it, not on "
                       "--threads; not an RLlib key; ppo-lstm splits whole chunks, at most one "
                       "part per chunk)")
             .at_least(1),
         &PpoConfig::minibatch_shards);
  b.bind(integer_field("num_epochs", "epochs",
                       "SGD passes over each batch" + rllib_note(d.num_epochs, r.num_epochs))
             .at_least(1),
         &PpoConfig::num_epochs);
  b.bind(real_field("clip_param", "", "Surrogate clip epsilon").above(0), &PpoConfig::clip_param);
  b.bind(real_field("vf_clip_param", "",
                    "Squared value error is clamped to [0, vf_clip_param]; 0 = no clamp" +
                        rllib_note(d.vf_clip_param, r.vf_clip_param))
             .at_least(0),
         &PpoConfig::vf_clip_param);
  b.bind(real_field("vf_loss_coeff", "", "Value loss weight").at_least(0),
         &PpoConfig::vf_loss_coeff);
  b.bind(real_field("entropy_coeff", "",
                    "Entropy bonus weight" + rllib_note(d.entropy_coeff, r.entropy_coeff))
             .at_least(0),
         &PpoConfig::entropy_coeff);
  b.bind(real_field("kl_coeff", "", "Initial KL penalty coefficient").at_least(0),
         &PpoConfig::kl_coeff);
  b.bind(real_field("kl_target", "", "KL target of the coefficient's adaptation").above(0),
         &PpoConfig::kl_target);
  b.bind(real_field("grad_clip", "", "Global-norm gradient clip; 0 = none").at_least(0),
         &PpoConfig::grad_clip);
  b.bind(integer_field("rollout_fragment_length", "steps",
                       "Steps per environment per iteration; 0 = batch / environments")
             .at_least(0),
         &PpoConfig::rollout_fragment_length);
  b.bind(string_field("hidden", hidden_help), &PpoConfig::hidden, HiddenSizesCodec{});
  return b;
}

}  // namespace

void declare_ppo_keys(config::Schema& schema, const std::string& section, const PpoConfig& d,
                      const std::string& hidden_help) {
  ppo_bindings(d, hidden_help).declare(schema, section, d);
}

PpoConfig ppo_config_from(const config::Config& config, const std::string& section) {
  return ppo_bindings(PpoConfig{}, "").read(config, section);
}

void declare_ppo_keys(config::Schema& schema) {
  declare_ppo_keys(schema, "ppo", PpoConfig{},
                   "Hidden layer sizes of actor and critic, comma-separated (paper: "
                   "512,256,128)");
}

PpoConfig ppo_config_from(const config::Config& config) { return ppo_config_from(config, "ppo"); }

void declare_vf_normalize_key(config::Schema& schema, const std::string& section, bool default_on) {
  schema.add(config::bool_key(section + ".vf_normalize", default_on,
                              "Train the critic on value targets standardised by their running "
                              "mean and variance, de-normalised for GAE (MAPPO's ValueNorm, "
                              "PopArt-free)"));
}

void declare_obs_normalize_key(config::Schema& schema, const std::string& section) {
  schema.add(config::bool_key(section + ".obs_normalize", false,
                              "Standardise every observation feature by its running mean and "
                              "variance, clipped to [-10, 10], updated after each iteration "
                              "(RLlib's MeanStdFilter); checkpoints keep the moments"));
}

int ppo_fragment_length(const PpoConfig& c, const TrainSettings& t, int fleet_size) {
  if (c.rollout_fragment_length > 0) return c.rollout_fragment_length;
  const int64_t per_env = t.count_steps_by == StepCount::kEnvSteps
                              ? c.train_batch_size / t.envs()
                              : c.train_batch_size / (static_cast<int64_t>(t.envs()) * fleet_size);
  return static_cast<int>(std::max<int64_t>(1, per_env));
}

}  // namespace uavmarl
