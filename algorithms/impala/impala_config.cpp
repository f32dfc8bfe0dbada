#include "algorithms/impala/impala_config.h"

#include "algorithms/ppo/ppo_config.h"  // parse_hidden_sizes

namespace uavmarl {

void declare_impala_keys(config::Schema& schema, const std::string& prefix) {
  using namespace config;
  const auto key = [&](const char* name) { return prefix + "." + name; };
  schema.add(real_key(key("lr"), 5e-4, "", "Adam learning rate").above(0));
  schema.add(real_key(key("gamma"), 0.99, "", "Discount").in_range(0, 1));
  schema.add(integer_key(key("rollout_fragment_length"), 50, "steps",
                         "Steps per environment in one actor's fragment")
                 .at_least(1));
  schema.add(count_key(key("train_batch_size"), 500, "steps",
                       "Steps per learner update, counted as train.count_steps_by; the "
                       "learner takes whole fragments until it has at least this many")
                 .at_least(1));
  schema.add(
      integer_key(key("num_epochs"), 1, "epochs", "Passes over each batch, one gradient step each")
          .at_least(1));
  schema.add(real_key(key("entropy_coeff"), 0.01, "", "Entropy bonus weight").at_least(0));
  schema.add(real_key(key("vf_loss_coeff"), 0.5, "", "Value loss weight").at_least(0));
  schema.add(
      real_key(key("grad_clip"), 40.0, "", "Global-norm gradient clip; 0 = none").at_least(0));
  schema.add(integer_key(key("learner_queue_size"), 16, "fragments",
                         "Fragments the learner queue holds before actors wait")
                 .at_least(1));
  schema.add(integer_key(key("broadcast_interval"), 1, "updates",
                         "Learner updates between weight broadcasts to the actors")
                 .at_least(1));
  schema.add(string_key(key("hidden"), "256,256",
                        "Hidden layer sizes of actor and critic, comma-separated"));
}

ImpalaConfig impala_config_from(const config::Config& config, const std::string& prefix) {
  const auto key = [&](const char* name) { return prefix + "." + name; };
  ImpalaConfig c;
  c.lr = config.get_real(key("lr"));
  c.gamma = config.get_real(key("gamma"));
  c.rollout_fragment_length = config.get_int(key("rollout_fragment_length"));
  c.train_batch_size = config.get_count(key("train_batch_size"));
  c.num_epochs = config.get_int(key("num_epochs"));
  c.entropy_coeff = config.get_real(key("entropy_coeff"));
  c.vf_loss_coeff = config.get_real(key("vf_loss_coeff"));
  c.grad_clip = config.get_real(key("grad_clip"));
  c.learner_queue_size = config.get_int(key("learner_queue_size"));
  c.broadcast_interval = config.get_int(key("broadcast_interval"));
  c.hidden = parse_hidden_sizes(config.get_string(key("hidden")), key("hidden"));
  return c;
}

}  // namespace uavmarl
