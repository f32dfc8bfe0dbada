// A2C's loss (RLlib's A3C torch policy) against values worked out by hand, summed and
// averaged over the batch.
#include "algorithms/a2c/a2c_loss.h"

#include <gtest/gtest.h>

#include <vector>

namespace uavmarl {
namespace {

// Two samples: logp (-0.5, -2), A (2, -1), V (1, 0), V_target (3, 0.5), H (1.5, 0.5).
struct Batch {
  std::vector<float> logp = {-0.5f, -2.0f}, advantages = {2.0f, -1.0f}, values = {1.0f, 0.0f},
                     targets = {3.0f, 0.5f}, entropy = {1.5f, 0.5f};
  std::vector<float> dlogp = std::vector<float>(2), dvalue = std::vector<float>(2);
  A2cLoss run(LossReduction reduction) {
    return a2c_loss(logp, advantages, values, targets, entropy, {0.5, 0.01, reduction}, dlogp,
                    dvalue);
  }
};

TEST(A2cLoss, SummedAsRllibsA3c) {
  Batch b;
  const A2cLoss loss = b.run(LossReduction::kSum);
  // pi_err = -(-0.5 * 2 + -2 * -1) = -(−1 + 2) = -1
  EXPECT_DOUBLE_EQ(loss.policy_loss, -1.0);
  // value_err = 0.5 ((1 - 3)^2 + (0 - 0.5)^2) = 0.5 (4 + 0.25) = 2.125
  EXPECT_DOUBLE_EQ(loss.value_loss, 2.125);
  EXPECT_DOUBLE_EQ(loss.entropy, 2.0);
  // total = -1 + 0.5 * 2.125 - 0.01 * 2 = 0.0425
  EXPECT_NEAR(loss.total, 0.0425, 1e-12);
  // d total / d logp_j = -A_j; d total / d V_j = vf (V_j - target_j); d total / d H = -ent.
  EXPECT_FLOAT_EQ(b.dlogp[0], -2.0f);
  EXPECT_FLOAT_EQ(b.dlogp[1], 1.0f);
  EXPECT_FLOAT_EQ(b.dvalue[0], -1.0f);   // 0.5 * (1 - 3)
  EXPECT_FLOAT_EQ(b.dvalue[1], -0.25f);  // 0.5 * (0 - 0.5)
  EXPECT_DOUBLE_EQ(loss.dtotal_dentropy, -0.01);
}

TEST(A2cLoss, MeanDividesEveryTermAndGradientByTheBatch) {
  Batch b;
  const A2cLoss loss = b.run(LossReduction::kMean);
  EXPECT_DOUBLE_EQ(loss.policy_loss, -0.5);
  EXPECT_DOUBLE_EQ(loss.value_loss, 1.0625);
  EXPECT_DOUBLE_EQ(loss.entropy, 1.0);
  EXPECT_NEAR(loss.total, 0.02125, 1e-12);
  EXPECT_FLOAT_EQ(b.dlogp[0], -1.0f);
  EXPECT_FLOAT_EQ(b.dlogp[1], 0.5f);
  EXPECT_FLOAT_EQ(b.dvalue[0], -0.5f);
  EXPECT_FLOAT_EQ(b.dvalue[1], -0.125f);
  EXPECT_DOUBLE_EQ(loss.dtotal_dentropy, -0.005);
}

TEST(A2cLoss, RefusesSpansOfDifferentLengths) {
  Batch b;
  b.targets.pop_back();
  EXPECT_THROW(b.run(LossReduction::kSum), std::invalid_argument);
}

}  // namespace
}  // namespace uavmarl
