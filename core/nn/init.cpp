#include "core/nn/init.h"

#include <cmath>
#include <numbers>

namespace uavmarl::nn {

double NormalSampler::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = 1.0 - rng_.uniform();  // in (0, 1]: log(u1) is finite
  const double u2 = rng_.uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

template <class S>
void fill_normal(Rng& rng, MatrixRef<S> values) {
  NormalSampler normal(rng);
  for (Index r = 0; r < values.rows(); ++r) {
    for (Index c = 0; c < values.cols(); ++c) values(r, c) = static_cast<S>(normal.next());
  }
}

template <class S>
void normc_init(Rng& rng, S std, MatrixRef<S> weight) {
  fill_normal<S>(rng, weight);
  for (Index r = 0; r < weight.rows(); ++r) {
    const double norm = weight.row(r).template cast<double>().norm();
    if (norm > 0.0) weight.row(r) *= static_cast<S>(static_cast<double>(std) / norm);
  }
}

template <class S>
void uniform_init(Rng& rng, S bound, MatrixRef<S> values) {
  for (Index r = 0; r < values.rows(); ++r) {
    for (Index c = 0; c < values.cols(); ++c) {
      values(r, c) = static_cast<S>((2.0 * rng.uniform() - 1.0) * static_cast<double>(bound));
    }
  }
}

template <class S>
void xavier_uniform_init(Rng& rng, MatrixRef<S> weight) {
  const double fans = static_cast<double>(weight.rows() + weight.cols());
  uniform_init<S>(rng, static_cast<S>(std::sqrt(6.0 / fans)), weight);
}

#define UAVMARL_NN_INSTANTIATE(S)                       \
  template void fill_normal<S>(Rng&, MatrixRef<S>);     \
  template void normc_init<S>(Rng&, S, MatrixRef<S>);   \
  template void uniform_init<S>(Rng&, S, MatrixRef<S>); \
  template void xavier_uniform_init<S>(Rng&, MatrixRef<S>);
UAVMARL_NN_INSTANTIATE(float)
UAVMARL_NN_INSTANTIATE(double)
#undef UAVMARL_NN_INSTANTIATE

}  // namespace uavmarl::nn
