// The template plug-in's one change (plugins/template/spo_loss.h): the Simple Policy
// Optimization loss, -(r A - |A| / (2 eps) (r - 1)^2), and its derivative in log p, checked
// against values worked out by hand and against finite differences.
#include <gtest/gtest.h>

#include <cmath>

#include "plugins/template/spo_loss.h"

namespace {

TEST(TemplateSpoLoss, AtRatioOneItIsMinusTheAdvantageWithPpoGradient) {
  // r = 1: the penalty and its slope vanish; loss -A, d loss / d logp = -A (as PPO's).
  const auto term = spo::spo_surrogate(2.5, -1.2, -1.2, 0.2);
  EXPECT_DOUBLE_EQ(term.loss, -2.5);
  EXPECT_DOUBLE_EQ(term.dloss_dlogp, -2.5);
}

TEST(TemplateSpoLoss, TheQuadraticPenaltyPullsTheRatioBack) {
  // A = 1, eps = 0.2, r = e^0.5: loss = -(r - (r - 1)^2 / 0.4).
  const double r = std::exp(0.5);
  const auto term = spo::spo_surrogate(1.0, 0.5, 0.0, 0.2);
  EXPECT_NEAR(term.loss, -(r - (r - 1) * (r - 1) / 0.4), 1e-12);
  // Past r = 1 + eps the slope turns: a larger ratio now raises the loss.
  EXPECT_GT(term.dloss_dlogp, 0.0);
  // A negative advantage and r below 1 - eps: the penalty (of |A|) pulls r back up.
  const auto negative = spo::spo_surrogate(-1.0, -0.5, 0.0, 0.2);
  EXPECT_LT(negative.dloss_dlogp, 0.0);
}

TEST(TemplateSpoLoss, TheGradientIsTheLossDerivativeInLogProbability) {
  const double h = 1e-6;
  for (double advantage : {-3.0, -0.4, 0.7, 2.0}) {
    for (double logp : {-2.0, -1.0, -0.6, -0.1}) {
      const double old_logp = -0.8;
      const auto term = spo::spo_surrogate(advantage, logp, old_logp, 0.2);
      const double numeric = (spo::spo_surrogate(advantage, logp + h, old_logp, 0.2).loss -
                              spo::spo_surrogate(advantage, logp - h, old_logp, 0.2).loss) /
                             (2 * h);
      EXPECT_NEAR(term.dloss_dlogp, numeric, 1e-5) << "A " << advantage << " logp " << logp;
    }
  }
}

}  // namespace
