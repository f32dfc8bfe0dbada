// mappo's network (ActorCritic with a centralised critic): the critic reads the whole
// input [observation ; global state], the actor only its first observation_size rows, so
// its logits ignore the global state and bare observations act alike. Both gradients are
// checked against central finite differences of a loss that depends on both outputs, the
// loss summed in double (the network is float: a wide step, a loose tolerance, as
// shared_trunk_net_test.cpp does).
#include <gtest/gtest.h>

#include "algorithms/common/actor_critic.h"
#include "core/env/env.h"
#include "core/nn/init.h"
#include "core/random/rng.h"
#include "tests/algorithms/policy_value_gradient_check.h"

namespace uavmarl {
namespace {

constexpr int kObs = 6, kGlobal = 5, kInput = kObs + kGlobal, kBatch = 4;

nn::Matrix<float> random_matrix(nn::Index rows, nn::Index cols, uint64_t seed) {
  Rng rng(seed);
  nn::Matrix<float> m(rows, cols);
  nn::fill_normal<float>(rng, m);
  return m;
}

TEST(MappoNet, CriticReadsTheWholeInputTheActorOnlyTheObservation) {
  ActorCritic net(kObs, {16, 8}, 1, nn::Precision::kF32, kInput);
  EXPECT_EQ(net.params().find("actor/0/weight")->value.cols(), kObs);
  EXPECT_EQ(net.params().find("critic/0/weight")->value.cols(), kInput);
  const nn::Matrix<float> input = random_matrix(kInput, kBatch, 2);
  const nn::Matrix<float> logits = net.forward(input).logits;
  const nn::Matrix<float> values = net.forward(input).values;
  nn::Matrix<float> other = input;
  other.bottomRows(kGlobal) = random_matrix(kGlobal, kBatch, 3);
  EXPECT_EQ(nn::Matrix<float>(net.forward_logits(other)), logits);  // ignores the global state
  EXPECT_NE(nn::Matrix<float>(net.forward_values(other)), values);  // reads it
  const nn::Matrix<float> obs = input.topRows(kObs);
  EXPECT_EQ(nn::Matrix<float>(net.forward_logits(obs)), logits);  // acting: observations alone
  const auto acting = net.share_parameters();
  EXPECT_EQ(nn::Matrix<float>(acting->forward_logits(obs)), logits);
}

TEST(MappoNet, ActorAndCriticGradientsMatchFiniteDifferences) {
  ActorCritic net(kObs, {16, 8}, 4, nn::Precision::kF32, kInput);
  const nn::Matrix<float> input = random_matrix(kInput, kBatch, 5);
  const nn::Matrix<float> logits_grad = random_matrix(kActionCount, kBatch, 6);
  const nn::Matrix<float> value_grad = random_matrix(1, kBatch, 7);
  test::expect_policy_value_gradients(net, input, logits_grad, value_grad);
  // The critic's first layer has a gradient on its global-state columns too.
  EXPECT_GT(net.params().find("critic/0/weight")->grad.rightCols(kGlobal).norm(), 0.0f);
}

}  // namespace
}  // namespace uavmarl
