// APPO (algorithms/README.md, "APPO"): IMPALA's actors, queue, learner and V-trace
// (algorithms/impala/impala.h) with RLlib's APPO policy loss (appo_policy_loss.h): a target
// network as V-trace's target policy, PPO's clipped surrogate, an optional KL term. The
// value loss 0.5 mean((V - vs)^2), the entropy bonus and grad_clip 40 by global norm are
// IMPALA's. APPO's keys are appo.* (the IMPALA keys it shares, and appo_config.h's own).
#pragma once

#include <memory>

#include "algorithms/impala/impala.h"

namespace uavmarl {

// The V-trace learner with APPO's policy loss, configured from CONTEXT's appo.* keys.
std::unique_ptr<Impala> make_appo(const TrainContext& context);

void register_appo(class Registry& registry);

}  // namespace uavmarl
