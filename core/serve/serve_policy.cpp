#include "core/serve/serve_policy.h"

#include "core/config/run_keys.h"

namespace uavmarl {

ServePolicy serve_policy(const Registry& registry, const config::Config& config,
                         const EnvConfig& env, std::shared_ptr<const Scenario> scenario,
                         const std::string& checkpoint_path) {
  ServePolicy policy;
  if (!checkpoint_path.empty()) {
    const std::string precision =
        config.schema().contains("nn.precision") ? config.get_text("nn.precision") : "";
    policy.checkpoint = std::make_shared<LoadedCheckpoint>(load_checkpoint(
        checkpoint_path, registry, config.schema(), env, std::move(scenario), precision));
    policy.name = policy.checkpoint->algorithm;
    policy.make = checkpoint_policy_factory(policy.checkpoint);
    return policy;
  }
  const PolicyEntry& entry = registry.policy(config::eval_settings_from(config).policy);
  policy.name = entry.name;
  policy.make = entry.make;
  return policy;
}

}  // namespace uavmarl
