// Value-target normalisation (MAPPO's ValueNorm without PopArt, Yu et al. 2022): the critic
// is trained on targets standardised by the running mean and variance of every target seen
// so far, and its outputs are de-normalised (x std + mean) before GAE and bootstrapping.
// The running moments are exact, not an EMA: Chan et al.'s parallel form of Welford's
// update in double, one batch at a time, so a batch of n targets counts as n samples and
// the result does not depend on how the targets were split into batches (up to rounding).
// The variance is floored at 1e-2 (ValueNorm's clamp) so that constant targets do not blow
// normalised values up. Before any update the normaliser is the identity (mean 0, std 1).
#pragma once

#include <cstdint>
#include <span>

namespace uavmarl {

class ValueNormalizer {
 public:
  static constexpr double kMinVariance = 1e-2;

  // Adds TARGETS (returns) to the running moments.
  void update(std::span<const float> targets);

  double count() const { return count_; }  // targets seen
  double mean() const { return mean_; }
  double variance() const { return count_ > 0 ? m2_ / count_ : 1.0; }  // population
  double std() const;  // sqrt(max(variance, kMinVariance)); 1 before any update

  float normalize(float x) const { return static_cast<float>((x - mean_) * inv_std_); }
  float denormalize(float x) const { return static_cast<float>(x * std_ + mean_); }
  // OUT = normalize(IN), element-wise (the spans may be the same).
  void normalize(std::span<const float> in, std::span<float> out) const;

  // The whole state, for checkpoints: restoring it gives back the same bits.
  struct State {
    double count = 0, mean = 0, m2 = 0;
  };
  State state() const { return {count_, mean_, m2_}; }
  void set_state(const State& state);

 private:
  void refresh_scale();
  double count_ = 0, mean_ = 0, m2_ = 0;  // m2: sum of squared deviations from the mean
  double std_ = 1, inv_std_ = 1;
};

}  // namespace uavmarl
