// PPO's loss terms and KL adaptation against values worked out by hand.
#include "algorithms/ppo/ppo_loss.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uavmarl {
namespace {

TEST(PpoSurrogate, InsideTheClipRangeIsTheRatioTimesTheAdvantage) {
  // r = e^{0.1} = 1.10517 within [0.7, 1.3]; A = 2: loss = -2.21034, dloss/dlogp = -A r.
  const SurrogateTerm t = ppo_surrogate(2.0, std::log(0.5) + 0.1, std::log(0.5), 0.3);
  EXPECT_NEAR(t.loss, -2.0 * std::exp(0.1), 1e-12);
  EXPECT_NEAR(t.dloss_dlogp, -2.0 * std::exp(0.1), 1e-12);
}

TEST(PpoSurrogate, PositiveAdvantageIsClippedAboveOnePlusEpsilon) {
  // r = 2 > 1.3, A = 1: min(2, 1.3) = 1.3 from the clipped term, which has no gradient.
  const SurrogateTerm t = ppo_surrogate(1.0, std::log(2.0), 0.0, 0.3);
  EXPECT_NEAR(t.loss, -1.3, 1e-12);
  EXPECT_EQ(t.dloss_dlogp, 0.0);
}

TEST(PpoSurrogate, NegativeAdvantageKeepsTheGradientWhenTheRatioGrows) {
  // r = 2, A = -1: unclipped -2 < clipped -1.3, so the minimum is unclipped: loss 2, grad 2.
  const SurrogateTerm t = ppo_surrogate(-1.0, std::log(2.0), 0.0, 0.3);
  EXPECT_NEAR(t.loss, 2.0, 1e-12);
  EXPECT_NEAR(t.dloss_dlogp, 2.0, 1e-12);
  // r = 0.5 < 0.7, A = -1: clipped -0.7 < unclipped -0.5: loss 0.7, no gradient.
  const SurrogateTerm low = ppo_surrogate(-1.0, std::log(0.5), 0.0, 0.3);
  EXPECT_NEAR(low.loss, 0.7, 1e-12);
  EXPECT_EQ(low.dloss_dlogp, 0.0);
}

TEST(PpoValueError, ClampedAtVfClipWithNoGradientBeyond) {
  const ValueTerm inside = ppo_value_error(3.0, 1.0, 10.0);  // (3 - 1)^2 = 4
  EXPECT_DOUBLE_EQ(inside.loss, 4.0);
  EXPECT_DOUBLE_EQ(inside.dloss_dvalue, 4.0);                // 2 (V - target)
  const ValueTerm beyond = ppo_value_error(0.0, 5.0, 10.0);  // 25 -> 10
  EXPECT_DOUBLE_EQ(beyond.loss, 10.0);
  EXPECT_DOUBLE_EQ(beyond.dloss_dvalue, 0.0);
}

TEST(PpoValueError, ZeroVfClipMeansNoClamp) {
  const ValueTerm far = ppo_value_error(0.0, 500.0, 0.0);
  EXPECT_DOUBLE_EQ(far.loss, 250000.0);
  EXPECT_DOUBLE_EQ(far.dloss_dvalue, -1000.0);
}

TEST(PpoKlAdaptation, RaisesLowersOrKeepsTheCoefficient) {
  EXPECT_DOUBLE_EQ(adapt_kl_coeff(0.2, 0.03, 0.01), 0.3);   // > 2 target: x 1.5
  EXPECT_DOUBLE_EQ(adapt_kl_coeff(0.2, 0.004, 0.01), 0.1);  // < target / 2: x 0.5
  EXPECT_DOUBLE_EQ(adapt_kl_coeff(0.2, 0.01, 0.01), 0.2);   // in between: kept
  EXPECT_DOUBLE_EQ(adapt_kl_coeff(0.2, 0.02, 0.01), 0.2);   // exactly 2 target: kept
  EXPECT_DOUBLE_EQ(adapt_kl_coeff(0.2, 0.005, 0.01), 0.2);  // exactly target / 2: kept
}

}  // namespace
}  // namespace uavmarl
