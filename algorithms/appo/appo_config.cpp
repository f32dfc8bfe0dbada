#include "algorithms/appo/appo_config.h"

#include "core/config/field_binding.h"

#include "algorithms/impala/impala_config.h"

namespace uavmarl {

namespace {

const config::FieldBindings<AppoConfig>& appo_bindings() {
  using namespace config;
  static const FieldBindings<AppoConfig> b = [] {
    FieldBindings<AppoConfig> b;
    b.bind(real_field("clip_param", "", "Surrogate clip epsilon").above(0),
           &AppoConfig::clip_param);
    b.bind(integer_field("target_update_freq", "updates",
                         "Learner updates between copies of the policy into the target network")
               .at_least(1),
           &AppoConfig::target_update_freq);
    b.bind(bool_field("use_kl_loss",
                      "Add kl_coeff KL(target || policy) to the loss, kl_coeff adapted"),
           &AppoConfig::use_kl_loss);
    b.bind(real_field("kl_coeff", "", "Initial KL coefficient (use_kl_loss)").at_least(0),
           &AppoConfig::kl_coeff);
    b.bind(real_field("kl_target", "", "KL target of the coefficient's adaptation").above(0),
           &AppoConfig::kl_target);
    return b;
  }();
  return b;
}

}  // namespace

void declare_appo_keys(config::Schema& schema) {
  declare_impala_keys(schema, "appo");
  appo_bindings().declare(schema, "appo", AppoConfig{});
}

AppoConfig appo_config_from(const config::Config& config) {
  return appo_bindings().read(config, "appo");
}

}  // namespace uavmarl
