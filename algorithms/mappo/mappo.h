// MAPPO (algorithms/README.md, "mappo"; Yu et al. 2022), registered as `mappo`: PPO with a
// centralised critic. The actor is the decentralised policy every UAV shares, on its own
// observation, so execution is unchanged: a checkpoint's policy is the same NetPolicy over
// the actor as ppo's, and evaluation never needs the global state. The critic reads the
// UAV's observation followed by the global state relative to it (core/env/global_state.h),
// which the VecEnv writes with each step (its centralised inputs), the final state of a
// timed-out episode included, so truncation bootstraps from the critic's own input.
//
// The learner is PPO's own (ppo.h, PpoVariant::centralised_critic): the same sampling,
// GAE, standardised advantages, minibatch shards summed in a fixed order, clipped
// surrogate, KL adaptation, Adam, gradient clipping and diagnostics scalars. With
// mappo.vf_normalize (default on) the critic learns value targets standardised by their
// running mean and variance (value_normalizer.h: exact running moments, PopArt-free),
// its outputs de-normalised before GAE and bootstrapping; checkpoints store the moments.
//
// Keys: mappo.*, ppo's keys with ppo's defaults (declare_ppo_keys), plus
// mappo.vf_normalize.
#pragma once

#include "core/config/schema.h"

namespace uavmarl {

class Registry;

void declare_mappo_keys(config::Schema& schema);
void register_mappo(Registry& registry);

}  // namespace uavmarl
