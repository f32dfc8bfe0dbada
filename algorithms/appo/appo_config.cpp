#include "algorithms/appo/appo_config.h"

#include "algorithms/impala/impala_config.h"

namespace uavmarl {

void declare_appo_keys(config::Schema& schema) {
  using namespace config;
  declare_impala_keys(schema, "appo");
  schema.add(real_key("appo.clip_param", 0.4, "", "Surrogate clip epsilon").above(0));
  schema.add(integer_key("appo.target_update_freq", 1, "updates",
                         "Learner updates between copies of the policy into the target network")
                 .at_least(1));
  schema.add(bool_key("appo.use_kl_loss", false,
                      "Add kl_coeff KL(target || policy) to the loss, kl_coeff adapted"));
  schema.add(
      real_key("appo.kl_coeff", 1.0, "", "Initial KL coefficient (use_kl_loss)").at_least(0));
  schema.add(
      real_key("appo.kl_target", 0.01, "", "KL target of the coefficient's adaptation").above(0));
}

AppoConfig appo_config_from(const config::Config& config) {
  AppoConfig c;
  c.clip_param = config.get_real("appo.clip_param");
  c.target_update_freq = config.get_int("appo.target_update_freq");
  c.use_kl_loss = config.get_bool("appo.use_kl_loss");
  c.kl_coeff = config.get_real("appo.kl_coeff");
  c.kl_target = config.get_real("appo.kl_target");
  return c;
}

}  // namespace uavmarl
