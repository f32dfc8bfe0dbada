// `uavmarl bench nn`: the learner's arithmetic on the paper's network (observation of
// N = 8 UAVs, hidden 512-256-128, tanh, separate actor and critic, minibatch 128, float32):
//   - SGD throughput in sample-gradient passes per second (forward, backward and an Adam
//     step of actor and critic over one minibatch, counted as its samples);
//   - the same matrix products alone, with the same shapes, as the machine's ceiling for
//     this work, measured in the same run; the ratio of the two is reported;
//   - the latency of one acting step for 8 UAVs (actor forward and argmax).
#pragma once

#include <vector>

#include "core/bench/bench_row.h"

namespace uavmarl {

struct NnBenchOptions {
  int observation_size = 48;  // 27 + 3 (N - 1) at N = 8
  std::vector<int> hidden = {512, 256, 128};
  int minibatch = 128;
  int acting_batch = 8;
  int repeats = 5;
  double seconds_per_repeat = 0.5;
};

std::vector<BenchRow> bench_nn(const NnBenchOptions& options);

}  // namespace uavmarl
