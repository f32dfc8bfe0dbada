// Observation normalisation (RLlib's MeanStdFilter, `observation_filter`): every input
// feature is standardised by the running mean and variance of every sample seen so far,
// then clipped to [-kClip, kClip]. The moments are exact (Chan et al.'s merge in double, as
// value_normalizer.h), updated once per training iteration from the batch just sampled;
// the scale the network sees is frozen in between (freeze()), so a batch is sampled and
// learned under one and the same normalisation, and old and new log-probabilities compare
// like with like. Before the first freeze() it is the identity.
//
// The variance is floored at kMinVariance so that a constant feature (a zero-filled slot,
// a flag that never changes) maps to 0 instead of blowing up.
#pragma once

#include <cstdint>
#include <vector>

#include "core/nn/tensor.h"

namespace uavmarl {

class ObsNormalizer {
 public:
  static constexpr double kMinVariance = 1e-4;
  static constexpr float kClip = 10.0f;  // RLlib's MeanStdFilter default

  explicit ObsNormalizer(int size);

  int size() const { return static_cast<int>(mean_.size()); }
  // Adds the columns of BATCH (size() x samples) to the running moments.
  void update(const nn::ConstMatrixRef<float>& batch);
  // The scale apply() uses becomes that of the moments so far.
  void freeze();
  // OUT = clip((IN - mean) / std) with the frozen scale, column by column; IN holds the
  // first in.rows() <= size() features (an actor reading a prefix of the critic's input).
  // OUT may alias IN.
  void apply(const nn::ConstMatrixRef<float>& in, nn::MatrixRef<float> out) const;

  // The running moments, for checkpoints; set_state() also freezes, and throws RunError
  // for a state of another width (a damaged checkpoint).
  struct State {
    double count = 0;
    std::vector<double> mean, m2;
  };
  State state() const { return {count_, mean_, m2_}; }
  void set_state(const State& state);

 private:
  double count_ = 0;
  std::vector<double> mean_, m2_;              // m2: sum of squared deviations, per feature
  std::vector<double> batch_mean_, batch_m2_;  // update()'s scratch, sized once
  std::vector<float> shift_, scale_;           // frozen: x' = (x - shift) * scale
};

}  // namespace uavmarl
