// The finite-difference check of a PolicyValueNet (algorithms/common/policy_value_net.h) in
// float: with L = sum(G_logits .* logits) + sum(G_value .* values), dL/dlogits = G_logits
// and dL/dvalues = G_value, so backward(G_logits, G_value) must give every parameter dL/dp,
// which central differences estimate. Float needs a wide step and a loose tolerance.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "algorithms/common/policy_value_net.h"

namespace uavmarl::test {

// Leaves the analytic gradients in NET's parameters, for checks of their own.
inline void expect_policy_value_gradients(PolicyValueNet& net, const nn::Matrix<float>& input,
                                          const nn::Matrix<float>& logits_grad,
                                          const nn::Matrix<float>& value_grad) {
  const auto loss = [&] {
    const PolicyValue out = net.forward(input);
    return static_cast<double>(
        (out.logits.cast<double>().array() * logits_grad.cast<double>().array()).sum() +
        (out.values.cast<double>().array() * value_grad.cast<double>().array()).sum());
  };
  net.params().zero_grad();
  net.forward(input);
  net.backward(logits_grad, value_grad);
  constexpr float kStep = 1e-2f;
  for (size_t i = 0; i < net.params().size(); ++i) {
    auto& p = net.params()[i];
    Eigen::MatrixXd numeric(p.value.rows(), p.value.cols());
    for (nn::Index k = 0; k < p.value.size(); ++k) {
      const float saved = p.value(k);
      p.value(k) = saved + kStep;
      const double up = loss();
      p.value(k) = saved - kStep;
      const double down = loss();
      p.value(k) = saved;
      numeric(k) = (up - down) / (2.0 * kStep);
    }
    const Eigen::MatrixXd analytic = p.grad.cast<double>();
    ASSERT_GT(numeric.norm(), 1e-3) << p.name;
    EXPECT_LT((analytic - numeric).norm() / (analytic.norm() + numeric.norm()), 1e-2) << p.name;
  }
}

}  // namespace uavmarl::test
