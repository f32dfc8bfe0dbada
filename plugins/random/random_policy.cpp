// The `random` baseline (algorithms/README.md, heuristic policies): every UAV picks one of the
// five actions uniformly. Seeded per episode, so evaluations repeat exactly.
#include "core/random/rng.h"
#include "plugins/plugin_api.h"

namespace uavmarl {
namespace {

class RandomPolicy final : public Policy {
 public:
  void begin_episode(const Env&, uint64_t episode_seed) override {
    rng_.reseed(derive_seed(episode_seed, 0x72616e646f6dULL));  // "random": own stream
  }
  void act(const Env&, std::span<const float>, std::span<int8_t> actions) override {
    for (int8_t& action : actions) action = static_cast<int8_t>(rng_.below(kActionCount));
  }

 private:
  Rng rng_;
};

}  // namespace
}  // namespace uavmarl

UAVMARL_PLUGIN_ENTRY {
  using namespace uavmarl;
  if (host_api_version == kPluginApiVersion) {
    registry->add_policy({
        .name = "random",
        .description = "uniform over the 5 actions (baseline)",
        .make = [](const PolicyContext&) { return std::make_unique<RandomPolicy>(); },
    });
  }
  return kPluginApiVersion;
}
