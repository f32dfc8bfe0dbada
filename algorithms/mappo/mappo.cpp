#include "algorithms/mappo/mappo.h"

#include <memory>

#include "algorithms/ppo/ppo.h"
#include "algorithms/ppo/ppo_config.h"
#include "core/registry.h"

namespace uavmarl {

void declare_mappo_keys(config::Schema& schema) {
  declare_ppo_keys(schema, "mappo", PpoConfig{},
                   "Hidden layer sizes of actor and critic, comma-separated (the critic's "
                   "input is the observation and the global state)");
  declare_vf_normalize_key(schema, "mappo", true);
  declare_obs_normalize_key(schema, "mappo");
}

void register_mappo(Registry& registry) {
  registry.add_algorithm({
      .name = "mappo",
      .description =
          "MAPPO: PPO with a centralised critic on observation + global state (not in the paper)",
      .key_section = "mappo",
      .declare_keys = declare_mappo_keys,
      .make =
          [](const TrainContext& c) {
            PpoVariant variant{.section = "mappo", .centralised_critic = true};
            variant.vf_normalize = c.config.get_bool("mappo.vf_normalize");
            variant.obs_normalize = c.config.get_bool("mappo.obs_normalize");
            return std::make_unique<Ppo>(c, variant);
          },
      .relative_cost = 1.0,
  });
}

}  // namespace uavmarl
