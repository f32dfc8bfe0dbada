#include "algorithms/common/obs_normalizer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.h"

namespace uavmarl {

ObsNormalizer::ObsNormalizer(int size)
    : mean_(size, 0.0),
      m2_(size, 0.0),
      batch_mean_(size),
      batch_m2_(size),
      shift_(size, 0.0f),
      scale_(size, 1.0f) {}

void ObsNormalizer::update(const nn::ConstMatrixRef<float>& batch) {
  if (batch.rows() != size()) throw std::logic_error("ObsNormalizer: batch of another width");
  const auto samples = batch.cols();
  if (samples == 0) return;
  const double n = static_cast<double>(samples);
  const int features = size();
  // The batch's own moments in two passes, then Chan et al.'s merge, feature by feature.
  std::fill(batch_mean_.begin(), batch_mean_.end(), 0.0);
  for (Eigen::Index s = 0; s < samples; ++s) {
    const float* column = batch.col(s).data();
    for (int f = 0; f < features; ++f) batch_mean_[f] += column[f];
  }
  for (double& m : batch_mean_) m /= n;
  std::fill(batch_m2_.begin(), batch_m2_.end(), 0.0);
  for (Eigen::Index s = 0; s < samples; ++s) {
    const float* column = batch.col(s).data();
    for (int f = 0; f < features; ++f) {
      const double d = column[f] - batch_mean_[f];
      batch_m2_[f] += d * d;
    }
  }
  const double total = count_ + n;
  for (int f = 0; f < features; ++f) {
    const double delta = batch_mean_[f] - mean_[f];
    mean_[f] += delta * (n / total);
    m2_[f] += batch_m2_[f] + delta * delta * (count_ * n / total);
  }
  count_ = total;
}

void ObsNormalizer::freeze() {
  for (int f = 0; f < size(); ++f) {
    if (count_ <= 0) {
      shift_[f] = 0.0f;
      scale_[f] = 1.0f;
      continue;
    }
    shift_[f] = static_cast<float>(mean_[f]);
    scale_[f] = static_cast<float>(1.0 / std::sqrt(std::max(m2_[f] / count_, kMinVariance)));
  }
}

void ObsNormalizer::apply(const nn::ConstMatrixRef<float>& in, nn::MatrixRef<float> out) const {
  const auto rows = static_cast<int>(in.rows());
  if (rows > size() || out.rows() != in.rows() || out.cols() != in.cols()) {
    throw std::logic_error("ObsNormalizer: apply to a matrix of another shape");
  }
  for (Eigen::Index s = 0; s < in.cols(); ++s) {
    const float* x = in.col(s).data();
    float* y = out.col(s).data();
    for (int f = 0; f < rows; ++f) {
      y[f] = std::clamp((x[f] - shift_[f]) * scale_[f], -kClip, kClip);
    }
  }
}

void ObsNormalizer::set_state(const State& state) {
  if (state.mean.size() != mean_.size() || state.m2.size() != m2_.size()) {
    throw RunError("observation normaliser of " + std::to_string(state.mean.size()) +
                   " features (and " + std::to_string(state.m2.size()) + " variances), expected " +
                   std::to_string(mean_.size()));
  }
  count_ = state.count;
  mean_ = state.mean;
  m2_ = state.m2;
  freeze();
}

}  // namespace uavmarl
