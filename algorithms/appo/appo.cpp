#include "algorithms/appo/appo.h"

#include "algorithms/appo/appo_config.h"
#include "algorithms/appo/appo_policy_loss.h"
#include "core/nn/precision.h"
#include "core/registry.h"

namespace uavmarl {

std::unique_ptr<Impala> make_appo(const TrainContext& context) {
  const ImpalaConfig shared = impala_config_from(context.config, "appo");
  const TrainSettings train = train_settings_from(context.config);
  const int fragment_samples =
      shared.rollout_fragment_length * train.envs_per_worker * context.env.fleet_size;
  auto loss = std::make_unique<AppoPolicyLoss>(
      appo_config_from(context.config),
      nn::MlpSpec::tanh_net(Env::observation_size(context.env), shared.hidden, kActionCount,
                            nn::precision_from(context.config)),
      fragment_samples);
  return std::make_unique<Impala>(context, "appo", std::move(loss));
}

void register_appo(Registry& registry) {
  registry.add_algorithm({
      .name = "appo",
      .description = "APPO: IMPALA with a clipped surrogate and a target network (RLlib defaults)",
      .key_section = "appo",
      .declare_keys = declare_appo_keys,
      .make = [](const TrainContext& c) { return make_appo(c); },
      .extra_threads = [](const config::Config& config,
                          int threads) { return actor_thread_count(config, threads); },
      .relative_cost = 0.25,
  });
}

}  // namespace uavmarl
