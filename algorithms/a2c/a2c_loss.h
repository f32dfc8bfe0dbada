// A2C's loss over one batch (algorithms/README.md, "A2C"), as RLlib's A3C torch policy:
//   pi_err    = -sum_j logp_j A_j
//   value_err = 0.5 sum_j (V_j - V_target_j)^2
//   entropy   = sum_j H_j
//   total     = pi_err + vf_coeff value_err - ent_coeff entropy
// Advantages are GAE's, not standardised. With LossReduction::kMean every sum is a mean
// over the batch instead. Apart from the networks, so the terms and their gradients can
// be checked against values worked out by hand.
#pragma once

#include <span>

namespace uavmarl {

enum class LossReduction { kSum, kMean };

struct A2cWeights {
  double vf_loss_coeff = 0.5;
  double entropy_coeff = 0.01;
  LossReduction reduction = LossReduction::kSum;
};

struct A2cLoss {
  double policy_loss;  // pi_err, reduced
  double value_loss;   // value_err, reduced, before vf_coeff
  double entropy;      // sum (or mean) of H
  double total;
  // d total / d H_j, the same for every sample: -ent_coeff (/ batch for kMean).
  double dtotal_dentropy;
};

// The loss of the batch, and per sample DLOGP[j] = d total / d logp_j and
// DVALUE[j] = d total / d V_j. All spans have the batch's length.
A2cLoss a2c_loss(std::span<const float> logp, std::span<const float> advantages,
                 std::span<const float> values, std::span<const float> value_targets,
                 std::span<const float> entropy, const A2cWeights& weights, std::span<float> dlogp,
                 std::span<float> dvalue);

}  // namespace uavmarl
