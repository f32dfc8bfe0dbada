// A policy from a training result file: `uavmarl eval --checkpoint FILE`. The file's own
// `config` attribute rebuilds the algorithm and its network; /train/checkpoint fills the
// weights. The evaluation's environment is the caller's, so a checkpoint from another
// network shape or fleet size is refused with the tensor and both shapes named.
#pragma once

#include <memory>
#include <string>

#include "core/algorithm.h"
#include "core/policy.h"
#include "core/registry.h"

namespace uavmarl {

struct LoadedCheckpoint {
  std::string algorithm;
  std::unique_ptr<Algorithm> trained;
};

// SCHEMA must declare every key of the file's configuration (run, train, env and the
// algorithms' keys). Throws UsageError for a file that is not a uavmarl training result,
// names an unknown algorithm, or does not fit ENV. PRECISION, when not empty, replaces the
// file's nn.precision: the weights are fp32 masters, so a checkpoint trained in bf16 acts
// in fp32 on a CPU without bf16 units, and the result records what really ran.
LoadedCheckpoint load_checkpoint(const std::string& path, const Registry& registry,
                                 const config::Schema& schema, const EnvConfig& env,
                                 std::shared_ptr<const Scenario> scenario,
                                 const std::string& precision = "");

// The trained policy of CHECKPOINT, as a factory whose every policy keeps CHECKPOINT alive.
// A trained policy borrows its network's parameters from the algorithm that made it
// (PolicyValueNet::share_parameters), so a policy that outlived the checkpoint would read
// freed weights: `serve --checkpoint` once kept only the policy, and crashed at its first step.
PolicyFactory checkpoint_policy_factory(std::shared_ptr<const LoadedCheckpoint> checkpoint);

}  // namespace uavmarl
