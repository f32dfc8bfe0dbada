#include "core/nn/adam.h"

#include <algorithm>
#include <cmath>

namespace uavmarl::nn {
namespace {

// Elements per chunk of the fused pass: 4 arrays of 4 KiB (float) fit L1 with room to
// spare. A multiple of every SIMD width, so the chunks start aligned as the tensors do.
constexpr Index kAdamChunk = 1024;

template <class S>
using FlatMap = Eigen::Map<Eigen::Array<S, Eigen::Dynamic, 1>, Eigen::AlignedMax>;
template <class S>
using ConstFlatMap = Eigen::Map<const Eigen::Array<S, Eigen::Dynamic, 1>, Eigen::AlignedMax>;

}  // namespace

template <class S>
Adam<S>::Adam(ParameterSet<S>& params, AdamOptions options) : options_(options) {
  params_.reserve(params.size());
  exp_avg_.reserve(params.size());
  exp_avg_sq_.reserve(params.size());
  for (std::size_t i = 0; i < params.size(); ++i) {
    params_.push_back(&params[i]);
    const Matrix<S>& value = params[i].value;
    exp_avg_.push_back(Matrix<S>::Zero(value.rows(), value.cols()));
    exp_avg_sq_.push_back(Matrix<S>::Zero(value.rows(), value.cols()));
  }
}

template <class S>
void Adam<S>::step(double lr) {
  ++step_count_;
  const auto t = static_cast<double>(step_count_);
  const double bias_correction1 = 1.0 - std::pow(options_.beta1, t);
  const double bias_correction2 = 1.0 - std::pow(options_.beta2, t);
  const auto lerp_weight = static_cast<S>(1.0 - options_.beta1);
  const auto beta2 = static_cast<S>(options_.beta2);
  const auto one_minus_beta2 = static_cast<S>(1.0 - options_.beta2);
  const auto neg_step_size = static_cast<S>(-(lr / bias_correction1));
  const auto bias_correction2_sqrt = static_cast<S>(std::sqrt(bias_correction2));
  const auto eps = static_cast<S>(options_.eps);
  for (std::size_t i = 0; i < exp_avg_.size(); ++i) {
    Parameter<S>& param = *params_[i];
    const Index size = param.value.size();
    S* const p_data = param.value.data();
    const S* const g_data = param.grad.data();
    S* const m_data = exp_avg_[i].data();
    S* const v_data = exp_avg_sq_[i].data();
    // One pass over memory: each chunk's three updates run while it is in L1, where three
    // whole-tensor passes each streamed the tensors from L2 or L3 (Adam was a quarter of a
    // bf16 SGD step). Per element the operations are Eigen's, as before: the same bits.
    for (Index start = 0; start < size; start += kAdamChunk) {
      const Index count = std::min(kAdamChunk, size - start);
      const ConstFlatMap<S> g(g_data + start, count);
      FlatMap<S> m(m_data + start, count);
      FlatMap<S> v(v_data + start, count);
      FlatMap<S> p(p_data + start, count);
      m = m + lerp_weight * (g - m);
      v = v * beta2 + (one_minus_beta2 * g) * g;
      p += (neg_step_size * m) / (v.sqrt() / bias_correction2_sqrt + eps);
    }
  }
}

template class Adam<float>;
template class Adam<double>;

}  // namespace uavmarl::nn
