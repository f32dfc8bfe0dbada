// A policy from a training result file: `uavmarl eval --checkpoint FILE`. The file's own
// `config` attribute rebuilds the algorithm and its network; /train/checkpoint fills the
// weights. The evaluation's environment is the caller's, so a checkpoint from another
// network shape or fleet size is refused with the tensor and both shapes named.
#pragma once

#include <memory>
#include <string>

#include "core/algorithm.h"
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

}  // namespace uavmarl
