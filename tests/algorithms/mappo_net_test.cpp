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
  // L = sum(G_logits .* logits) + sum(G_value .* values): dL/dlogits = G_logits, ...
  const nn::Matrix<float> logits_grad = random_matrix(kActionCount, kBatch, 6);
  const nn::Matrix<float> value_grad = random_matrix(1, kBatch, 7);
  const auto loss = [&] {
    const PolicyValue out = net.forward(input);
    return (out.logits.cast<double>().array() * logits_grad.cast<double>().array()).sum() +
           (out.values.cast<double>().array() * value_grad.cast<double>().array()).sum();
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
  // The critic's first layer has a gradient on its global-state columns too.
  EXPECT_GT(net.params().find("critic/0/weight")->grad.rightCols(kGlobal).norm(), 0.0f);
}

}  // namespace
}  // namespace uavmarl
