// The blocks of a UAV's observation (core/env/RULES.md section 7) as data: their order,
// sizes and fields, from which Env::observation_size sums the size and recordings write a
// readable description, so the two cannot disagree. observation.cpp writes the blocks in
// this order.
#pragma once

#include <string>
#include <vector>

#include "core/env/env_config.h"

namespace uavmarl {

struct ObservationBlock {
  std::string name;    // "own", "others", ...
  int size = 0;        // floats
  std::string fields;  // what the floats are
};

std::vector<ObservationBlock> observation_blocks(const EnvConfig& config);

// "own 0:5 (x, y, ...); others 5:26 7 x (dx, dy, age/max_steps) ...; ...".
std::string observation_layout(const EnvConfig& config);

}  // namespace uavmarl
