// What makes a result file self-describing (results/README.md, root attributes): the version
// and commit that made it, when, where, how it was invoked and the whole resolved
// configuration as INI text, enough to rerun it; and what the arithmetic ran on: the
// resolved nn.precision, the CPU's matrix ISA (cpu_isa) and the oneDNN version, since
// bf16 results depend on them.
#pragma once

#include <cstdint>
#include <string>

#include "core/io/file.h"

namespace uavmarl {

struct RunMetadata {
  std::string command_line;
  std::string config_ini;
  std::string algorithm;  // algorithm or heuristic policy name
  uint64_t seed = 0;
  int threads = 0;
  // nn.precision as resolved on this machine ("f32", "bf16"); empty: not written.
  std::string nn_precision;
};

void write_run_metadata(h5::File& file, const RunMetadata& metadata);

// "2026-12-13T17:41:00Z"
std::string utc_timestamp_now();

}  // namespace uavmarl
