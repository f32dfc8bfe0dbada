// `uavmarl bench osm`: the time `uavmarl scenario --osm` takes on a synthetic extract
// (core/osm/synthetic_extract.h), as XML and as PBF: reading, the depot rule, the CSV and
// its check, and the atomic write; not the drawing. The target is 5 s for a million
// nodes; `ratio` is the median over that target (below 1 meets it).
#pragma once

#include <cstdint>
#include <vector>

#include "core/bench/bench_row.h"
#include "core/env/env_config.h"

namespace uavmarl {

inline constexpr double kOsmImportTarget_s = 5.0;

struct OsmBenchOptions {
  int64_t nodes = 1'000'000;
  int repeats = 5;
  int threads = 0;  // PBF decoding; 0: all cores
};

std::vector<BenchRow> bench_osm(const EnvConfig& config, const OsmBenchOptions& options);

}  // namespace uavmarl
