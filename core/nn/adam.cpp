#include "core/nn/adam.h"

#include <cmath>

namespace uavmarl::nn {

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
    auto g = param.grad.array();
    auto m = exp_avg_[i].array();
    auto v = exp_avg_sq_[i].array();
    m = m + lerp_weight * (g - m);
    v = v * beta2 + (one_minus_beta2 * g) * g;
    param.value.array() += (neg_step_size * m) / (v.sqrt() / bias_correction2_sqrt + eps);
  }
}

template class Adam<float>;
template class Adam<double>;

}  // namespace uavmarl::nn
