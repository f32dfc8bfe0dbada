// The policy that drives a live simulation, chosen as `uavmarl eval` chooses it: the
// policy trained into a checkpoint file (--checkpoint FILE, see
// core/train/checkpoint_policy.h) or a registered heuristic (eval.policy, --policy).
#pragma once

#include <memory>
#include <string>

#include "core/config/config.h"
#include "core/policy.h"
#include "core/registry.h"
#include "core/train/checkpoint_policy.h"

namespace uavmarl {

struct ServePolicy {
  std::string name;  // the algorithm or heuristic
  // The loaded checkpoint, which every policy of MAKE holds; null for heuristics.
  std::shared_ptr<LoadedCheckpoint> checkpoint;
  PolicyFactory make;
};

// Throws UsageError for an unknown policy or a checkpoint that is not a training result
// or does not fit ENV.
ServePolicy serve_policy(const Registry& registry, const config::Config& config,
                         const EnvConfig& env, std::shared_ptr<const Scenario> scenario,
                         const std::string& checkpoint_path);

}  // namespace uavmarl
