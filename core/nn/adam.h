// Adam over a ParameterSet, step for step as torch.optim.Adam (the single-tensor CPU path,
// weight_decay 0, amsgrad off), which RLlib's torch policies use:
//   t += 1
//   m = lerp(m, g, 1 - beta1)  = m + (1 - beta1) (g - m)
//   v = v beta2 + ((1 - beta2) g) g
//   step_size = lr / (1 - beta1^t)                 (in double, as Python floats)
//   denom = sqrt(v) / sqrt(1 - beta2^t) + eps
//   p = p + (-step_size m) / denom
// Scalars are formed in double and rounded to the tensor type before the element-wise
// operations, in torch's operation order. The learning rate is given to every step, so a
// schedule needs no optimizer rebuild. The moments are torch's exp_avg / exp_avg_sq.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/nn/parameter_set.h"
#include "core/nn/tensor.h"

namespace uavmarl::nn {

struct AdamOptions {
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
};

template <class S>
class Adam {
 public:
  // Moments zero, one per tensor PARAMS holds now; those tensors are the ones step()
  // updates (the set may be moved afterwards: its entries stay where they are).
  explicit Adam(ParameterSet<S>& params, AdamOptions options = {});

  // One update of every parameter from its gradient, at learning rate LR.
  void step(double lr);

  const AdamOptions& options() const { return options_; }
  std::int64_t step_count() const { return step_count_; }
  std::size_t size() const { return params_.size(); }
  const Parameter<S>& parameter(std::size_t i) const { return *params_[i]; }
  Matrix<S>& exp_avg(std::size_t i) { return exp_avg_[i]; }
  const Matrix<S>& exp_avg(std::size_t i) const { return exp_avg_[i]; }
  Matrix<S>& exp_avg_sq(std::size_t i) { return exp_avg_sq_[i]; }
  const Matrix<S>& exp_avg_sq(std::size_t i) const { return exp_avg_sq_[i]; }
  // For a resumed run (parameter_io.h).
  void set_step_count(std::int64_t count) { step_count_ = count; }

 private:
  std::vector<Parameter<S>*> params_;
  AdamOptions options_;
  std::int64_t step_count_ = 0;
  std::vector<Matrix<S>> exp_avg_;
  std::vector<Matrix<S>> exp_avg_sq_;
};

extern template class Adam<float>;
extern template class Adam<double>;

}  // namespace uavmarl::nn
