// Registers the greedy dispatcher (greedy_dispatch.h) as the `greedy` policy.
#include "plugins/greedy/greedy_dispatch.h"
#include "plugins/plugin_api.h"

namespace uavmarl {
namespace {

class GreedyPolicy final : public Policy {
 public:
  explicit GreedyPolicy(const PolicyContext& context)
      : dispatcher_(context.env_config.fleet_size, context.env_config.max_active) {}
  void begin_episode(const Env&, uint64_t) override {}
  void act(const Env& env, std::span<const float>, std::span<int8_t> actions) override {
    dispatcher_.plan(env, actions);
  }

 private:
  GreedyDispatcher dispatcher_;
};

}  // namespace
}  // namespace uavmarl

UAVMARL_PLUGIN_ENTRY {
  using namespace uavmarl;
  if (host_api_version == kPluginApiVersion) {
    registry->add_policy({
        .name = "greedy",
        .description = "central earliest-deadline dispatcher with full state (baseline)",
        .make =
            [](const PolicyContext& context) { return std::make_unique<GreedyPolicy>(context); },
    });
  }
  return kPluginApiVersion;
}
