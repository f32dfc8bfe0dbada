// `uavmarl bench nn`: the learner's arithmetic on the paper's network (observation of
// N = 8 UAVs, hidden 512-256-128, tanh, separate actor and critic, minibatch 128 by
// default, bench.nn_minibatch: ppo's own default is 512), in each precision the CPU
// supports (f32; bf16 with fp32 accumulation where it has avx512_bf16 or AMX,
// nn/precision.h), every figure measured in the same run, repeats interleaved:
//   - SGD throughput in sample-gradient passes per second (forward, backward and an Adam
//     step of actor and critic over one minibatch, counted as its samples), on one thread
//     and on all threads (one independent network per thread);
//   - the same matrix products alone, with the same shapes, as the ceiling for this work
//     (bf16: on operands already in bf16), by our kernel and, in fp32, by oneDNN's fp32
//     matmul, the library product to measure ours against;
//   - the GFLOP/s of the layer-sized product, 256x512 weights by a 512x128 batch
//     (torch's 128x512 by 512x256), by the same kernels;
//   - every ratio of an SGD or product row: its share of the best product measured in its
//     precision (the faster of ours and oneDNN's; in bf16 ours is oneDNN's);
//   - the time of the Adam step alone (fp32 parameters, gradients and both moments of
//     actor and critic: memory traffic) and its share of the SGD step;
//   - the latency of one acting step for 8 UAVs (actor forward and argmax);
//   - with bf16, the bf16/f32 ratio of the one-thread SGD throughput, and the ratio bf16
//     would reach if only its products and the Adam step took time (the bound that fp32
//     optimizer state leaves).
#pragma once

#include <vector>

#include "core/bench/bench_row.h"
#include "core/nn/precision.h"

namespace uavmarl {

struct NnBenchOptions {
  int observation_size = 48;  // 27 + 3 (N - 1) at N = 8
  std::vector<int> hidden = {512, 256, 128};
  int minibatch = 128;  // bench.nn_minibatch
  int acting_batch = 8;
  int repeats = 5;
  double seconds_per_repeat = 0.5;
  int threads = 1;  // "all threads"; 1: that figure is not measured again
  std::vector<nn::Precision> precisions = {nn::Precision::kF32};
};

// The precisions this CPU runs: f32, and bf16 where it has avx512_bf16 or AMX.
std::vector<nn::Precision> supported_precisions(const nn::CpuFeatures& features);

std::vector<BenchRow> bench_nn(const NnBenchOptions& options);

}  // namespace uavmarl
