#include "algorithms/common/value_normalizer.h"

#include <algorithm>
#include <cmath>

namespace uavmarl {

void ValueNormalizer::update(std::span<const float> targets) {
  if (targets.empty()) return;
  // The batch's own moments in two passes, then Chan et al.'s merge.
  const double n = static_cast<double>(targets.size());
  double batch_mean = 0;
  for (const float x : targets) batch_mean += x;
  batch_mean /= n;
  double batch_m2 = 0;
  for (const float x : targets) {
    const double d = x - batch_mean;
    batch_m2 += d * d;
  }
  const double total = count_ + n;
  const double delta = batch_mean - mean_;
  mean_ += delta * (n / total);
  m2_ += batch_m2 + delta * delta * (count_ * n / total);
  count_ = total;
  refresh_scale();
}

double ValueNormalizer::std() const { return std_; }

void ValueNormalizer::normalize(std::span<const float> in, std::span<float> out) const {
  for (size_t i = 0; i < in.size(); ++i) out[i] = normalize(in[i]);
}

void ValueNormalizer::set_state(const State& state) {
  count_ = state.count;
  mean_ = state.mean;
  m2_ = state.m2;
  refresh_scale();
}

void ValueNormalizer::refresh_scale() {
  std_ = count_ > 0 ? std::sqrt(std::max(m2_ / count_, kMinVariance)) : 1.0;
  inv_std_ = 1.0 / std_;
}

}  // namespace uavmarl
