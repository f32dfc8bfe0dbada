// Keys of `uavmarl bench`: how long and how often each figure is measured.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/config/config.h"
#include "core/config/schema.h"

namespace uavmarl {

void declare_bench_keys(config::Schema& schema);

struct BenchSettings {
  int repeats = 5;
  int env_steps = 4000;
  int envs = 64;
  double train_seconds = 2.0;
  std::string algorithms;  // comma-separated; empty: all
  int64_t osm_nodes = 1'000'000;
  int nn_minibatch = 128;  // RLlib's; the ppo algorithm defaults to 512 (algorithms/README.md)
  std::vector<int> nn_hidden = {512, 256, 128};  // the paper's network
  int serve_connections = 16;
  int serve_requests = 20000;
  double serve_seconds = 5.0;
};

BenchSettings bench_settings_from(const config::Config& config);

}  // namespace uavmarl
