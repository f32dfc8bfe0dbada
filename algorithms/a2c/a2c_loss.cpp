#include "algorithms/a2c/a2c_loss.h"

#include <stdexcept>

namespace uavmarl {

A2cLoss a2c_loss(std::span<const float> logp, std::span<const float> advantages,
                 std::span<const float> values, std::span<const float> value_targets,
                 std::span<const float> entropy, const A2cWeights& weights, std::span<float> dlogp,
                 std::span<float> dvalue) {
  const size_t n = logp.size();
  if (advantages.size() != n || values.size() != n || value_targets.size() != n ||
      entropy.size() != n || dlogp.size() != n || dvalue.size() != n) {
    throw std::invalid_argument("a2c_loss: all spans must have the same length");
  }
  const double scale = weights.reduction == LossReduction::kMean && n > 0 ? 1.0 / n : 1.0;
  double pi_err = 0.0, value_err = 0.0, entropy_sum = 0.0;
  for (size_t j = 0; j < n; ++j) {
    const double error = static_cast<double>(values[j]) - value_targets[j];
    pi_err -= static_cast<double>(logp[j]) * advantages[j];
    value_err += 0.5 * error * error;
    entropy_sum += entropy[j];
    dlogp[j] = static_cast<float>(-advantages[j] * scale);
    dvalue[j] = static_cast<float>(weights.vf_loss_coeff * error * scale);
  }
  A2cLoss loss;
  loss.policy_loss = pi_err * scale;
  loss.value_loss = value_err * scale;
  loss.entropy = entropy_sum * scale;
  loss.total = loss.policy_loss + weights.vf_loss_coeff * loss.value_loss -
               weights.entropy_coeff * loss.entropy;
  loss.dtotal_dentropy = -weights.entropy_coeff * scale;
  return loss;
}

}  // namespace uavmarl
