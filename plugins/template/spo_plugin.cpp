// The plug-in's entry point: registers the algorithm `spo`, uavmarl's PPO (its networks,
// rollouts, GAE, minibatches, checkpoints) with the policy loss of spo_loss.h, under its
// own key section [spo], so `--spo.lr 1e-4` tunes it without touching ppo.
#include <memory>

#include "algorithms/ppo/ppo.h"
#include "algorithms/ppo/ppo_config.h"
#include "plugins/plugin_api.h"
#include "spo_loss.h"

namespace {

void declare_spo_keys(uavmarl::config::Schema& schema) {
  // PPO's keys and defaults, as [spo]; spo.clip_param is the eps of the penalty.
  uavmarl::declare_ppo_keys(schema, "spo", uavmarl::PpoConfig{},
                            "Hidden layer sizes of actor and critic");
}

std::unique_ptr<uavmarl::Algorithm> make_spo(const uavmarl::TrainContext& context) {
  uavmarl::PpoVariant variant;
  variant.section = "spo";
  variant.surrogate = &spo::spo_surrogate;
  return std::make_unique<uavmarl::Ppo>(context, variant);
}

}  // namespace

UAVMARL_PLUGIN_ENTRY {
  // Register only with a host of the same plug-in API; return ours either way, so that a
  // host of another version can say which two versions differ.
  if (host_api_version == uavmarl::kPluginApiVersion) {
    registry->add_algorithm({
        .name = "spo",
        .description = "PPO with the Simple Policy Optimization loss (template plug-in)",
        .key_section = "spo",
        .declare_keys = declare_spo_keys,
        .make = make_spo,
    });
  }
  return uavmarl::kPluginApiVersion;
}
