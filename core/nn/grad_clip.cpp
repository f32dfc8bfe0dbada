#include "core/nn/grad_clip.h"

#include <algorithm>
#include <cmath>

namespace uavmarl::nn {

namespace {

// Squares are summed in the tensor type (vectorised) over chunks this long, and the
// chunks in double, so a float set of a million entries keeps double-like accuracy.
constexpr Index kNormChunk = 256;

template <class S>
double squared_norm(const Matrix<S>& m) {
  const Eigen::Map<const Vector<S>> flat(m.data(), m.size());
  double sum = 0.0;
  for (Index start = 0; start < flat.size(); start += kNormChunk) {
    const Index count = std::min(kNormChunk, flat.size() - start);
    sum += static_cast<double>(flat.segment(start, count).squaredNorm());
  }
  return sum;
}

}  // namespace

template <class S>
double global_grad_norm(const ParameterSet<S>& params) {
  double sum = 0.0;
  for (std::size_t i = 0; i < params.size(); ++i) sum += squared_norm(params[i].grad);
  return std::sqrt(sum);
}

template <class S>
double clip_by_global_norm(ParameterSet<S>& params, double clip) {
  const double norm = global_grad_norm(params);
  const double factor = clip / (norm + kClipNormEpsilon);
  if (factor < 1.0) {
    const auto scale = static_cast<S>(factor);
    for (std::size_t i = 0; i < params.size(); ++i) params[i].grad *= scale;
  }
  return norm;
}

template double global_grad_norm<float>(const ParameterSet<float>&);
template double global_grad_norm<double>(const ParameterSet<double>&);
template double clip_by_global_norm<float>(ParameterSet<float>&, double);
template double clip_by_global_norm<double>(ParameterSet<double>&, double);

}  // namespace uavmarl::nn
