// Reading the file `uavmarl serve --replay FILE` plays (results/README.md: the config
// attribute, /eval/episodes, /eval/trajectories/<episode>), as untrusted input: every
// way it can be damaged is refused with UsageError (exit 2) naming the file and what is
// wrong, never a RunError or an allocation failure from deep inside. Sizes are checked
// before anything is allocated: each recording's shape against the stored configuration
// (its fleet, its episode length), and each dataset's declared size against what the
// file stores, so a forged extent of 10^7 rows never written costs nothing. The stored
// configuration goes through the key checks a typed one does; a stored scenario.file,
// a path on the machine that wrote the file, is read only as a scenario: a file that is
// not one is refused by name, its content never echoed.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/config/schema.h"
#include "core/env/env_config.h"
#include "core/env/scenario.h"

namespace uavmarl {

struct RecordedEpisode {
  int episode = 0;  // its index in the evaluation (/eval/trajectories/<episode>)
  std::uint64_t seed = 0;
  int steps = 0;
  std::vector<int8_t> actions;           // [steps, fleet]
  std::vector<int16_t> positions;        // [steps, fleet, 2]: before each step
  std::vector<int16_t> final_positions;  // [fleet, 2]
};

struct RecordedRun {
  EnvConfig env;
  std::shared_ptr<const Scenario> scenario;
  std::string policy;
  std::vector<RecordedEpisode> episodes;  // in episode order
};

// Reads PATH with SCHEMA (every key its stored configuration may name).
RecordedRun read_recorded_run(const std::string& path, const config::Schema& schema);

}  // namespace uavmarl
