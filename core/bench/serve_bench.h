// `uavmarl bench serve`: the HTTP server under the bounded load of core/serve/load_test.h
// (C connections, rounds of R requests, mixed GET /api/state and POST /api/requests, for at
// least a few seconds per measurement) while its live
// simulation runs at serve.steps_per_second with the given policy: latency quantiles per
// request kind, throughput, and the simulated steps per second the clock achieved
// meanwhile (ratio: to the asked pace).
#pragma once

#include <memory>
#include <vector>

#include "core/bench/bench_row.h"
#include "core/env/env_config.h"
#include "core/policy.h"
#include "core/serve/serve_keys.h"

namespace uavmarl {

struct ServeBenchOptions {
  int repeats = 5;
  int connections = 16;
  int requests = 20000;      // per round
  double min_seconds = 5.0;  // rounds repeat until this long: the window the steps are counted in
  ServeSettings settings;    // port and address are replaced: 127.0.0.1, a free port
};

std::vector<BenchRow> bench_serve(const EnvConfig& env, std::shared_ptr<const Scenario> scenario,
                                  const PolicyFactory& make_policy,
                                  const ServeBenchOptions& options);

}  // namespace uavmarl
