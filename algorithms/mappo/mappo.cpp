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
  registry.add_algorithm(
      {"mappo",
       "MAPPO: PPO with a centralised critic on observation + global state (not in the paper)",
       "mappo",
       declare_mappo_keys,
       [](const TrainContext& c) {
         PpoVariant variant;
         variant.section = "mappo";
         variant.centralised_critic = true;
         variant.vf_normalize = c.config.get_bool("mappo.vf_normalize");
         variant.obs_normalize = c.config.get_bool("mappo.obs_normalize");
         return std::make_unique<Ppo>(c, variant);
       },
       {},
       nullptr,
       1.0});
}

}  // namespace uavmarl
