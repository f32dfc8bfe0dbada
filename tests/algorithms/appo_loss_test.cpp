// IMPALA's and APPO's per-sample loss terms against values worked out by hand.
#include "algorithms/appo/appo_loss.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/impala/impala_loss.h"

namespace uavmarl {
namespace {

TEST(ImpalaLoss, PolicyAndValueTerms) {
  // -logpi * A: logpi = ln 0.25, A = 2 -> 2 ln 4 = 2.7726; d/dlogpi = -A.
  const PolicyTerm pi = impala_policy_term(2.0, std::log(0.25));
  EXPECT_NEAR(pi.loss, 2.0 * std::log(4.0), 1e-12);
  EXPECT_DOUBLE_EQ(pi.dloss_dlogp, -2.0);
  // 0.5 (V - vs)^2 with V = 3, vs = 1: 2; d/dV = 2.
  const VtraceValueTerm v = vtrace_value_term(3.0, 1.0);
  EXPECT_DOUBLE_EQ(v.loss, 2.0);
  EXPECT_DOUBLE_EQ(v.dloss_dvalue, 2.0);
}

TEST(AppoLoss, OnPolicyTheRatioIsOneAndTheGradientIsImpalas) {
  // mu = pi = pi_target = 0.5: is_ratio 1, ratio 1, loss -A, d/dlogp = -A.
  const double l = std::log(0.5);
  const AppoPolicyTerm t = appo_policy_term(3.0, l, l, l, 0.4);
  EXPECT_DOUBLE_EQ(t.is_ratio, 1.0);
  EXPECT_NEAR(t.loss, -3.0, 1e-12);
  EXPECT_NEAR(t.dloss_dlogp, -3.0, 1e-12);
}

TEST(AppoLoss, TheTargetRatioIsClampedAtTwo) {
  // mu = 0.6, pi_target = 0.2: mu / target = 3 -> is_ratio = 2. pi = 0.18:
  // ratio = 2 * 0.18 / 0.6 = 0.6, inside [0.6, 1.4] at its edge; A = 1:
  // min(0.6, 0.6) = 0.6 -> loss -0.6, gradient flows: -A * ratio = -0.6.
  const AppoPolicyTerm t = appo_policy_term(1.0, std::log(0.18), std::log(0.6), std::log(0.2), 0.4);
  EXPECT_NEAR(t.is_ratio, 2.0, 1e-12);
  EXPECT_NEAR(t.loss, -0.6, 1e-12);
  EXPECT_NEAR(t.dloss_dlogp, -0.6, 1e-12);
  // Below the clip range with a positive advantage the unclipped term is the minimum:
  // pi = 0.12 -> ratio 0.4; min(0.4, 0.6) = 0.4: loss -0.4, gradient -0.4.
  const AppoPolicyTerm low =
      appo_policy_term(1.0, std::log(0.12), std::log(0.6), std::log(0.2), 0.4);
  EXPECT_NEAR(low.loss, -0.4, 1e-12);
  EXPECT_NEAR(low.dloss_dlogp, -0.4, 1e-12);
}

TEST(AppoLoss, ClippedTermStopsTheGradient) {
  // mu = 0.5, target = 0.5 (is_ratio 1), pi = 0.8: ratio 1.6 > 1.4.
  // A = 2 > 0: min(3.2, 2.8) = 2.8 (clipped): loss -2.8, no gradient.
  const double mu = std::log(0.5);
  const AppoPolicyTerm up = appo_policy_term(2.0, std::log(0.8), mu, mu, 0.4);
  EXPECT_NEAR(up.loss, -2.8, 1e-12);
  EXPECT_DOUBLE_EQ(up.dloss_dlogp, 0.0);
  // A = -2 < 0: min(-3.2, -2.8) = -3.2 (unclipped): loss 3.2, d/dlogp = -A ratio = 3.2.
  const AppoPolicyTerm down = appo_policy_term(-2.0, std::log(0.8), mu, mu, 0.4);
  EXPECT_NEAR(down.loss, 3.2, 1e-12);
  EXPECT_NEAR(down.dloss_dlogp, 3.2, 1e-12);
  // pi = 0.1: ratio 0.2 < 0.6, A = -2: min(-0.4, -1.2) = -1.2 (clipped): loss 1.2, none.
  const AppoPolicyTerm low = appo_policy_term(-2.0, std::log(0.1), mu, mu, 0.4);
  EXPECT_NEAR(low.loss, 1.2, 1e-12);
  EXPECT_DOUBLE_EQ(low.dloss_dlogp, 0.0);
}

TEST(AppoLoss, TheTargetRatioIsNeverNegativeAndScalesTheRatio) {
  // mu = 0.1, target = 0.4: is_ratio = 0.25; pi = 0.2: ratio = 0.25 * 2 = 0.5 < 0.6.
  // A = 1: min(0.5, 0.6) = 0.5 -> loss -0.5, gradient -0.5.
  const AppoPolicyTerm t = appo_policy_term(1.0, std::log(0.2), std::log(0.1), std::log(0.4), 0.4);
  EXPECT_NEAR(t.is_ratio, 0.25, 1e-12);
  EXPECT_NEAR(t.loss, -0.5, 1e-12);
  EXPECT_NEAR(t.dloss_dlogp, -0.5, 1e-12);
}

}  // namespace
}  // namespace uavmarl
