// ppo-large's network: one trunk under a logits and a value head. The trunk must receive
// both heads' gradients (RLlib's vf_share_layers), checked against finite differences of
// a loss that depends on both outputs; the tensors are named as checkpoints store them;
// an acting copy shares the weights, and in bf16 the precision.
#include "algorithms/common/shared_trunk_net.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/env/env.h"
#include "core/nn/init.h"
#include "core/nn/precision.h"
#include "core/random/rng.h"
#include "tests/algorithms/policy_value_gradient_check.h"

namespace uavmarl {
namespace {

constexpr int kObs = 6, kBatch = 4;

nn::Matrix<float> random_matrix(nn::Index rows, nn::Index cols, uint64_t seed) {
  Rng rng(seed);
  nn::Matrix<float> m(rows, cols);
  nn::fill_normal<float>(rng, m);
  return m;
}

TEST(SharedTrunkNet, NamesTrunkAndHeadTensors) {
  SharedTrunkActorCritic net(kObs, {16, 8}, 1);
  std::vector<std::string> names;
  for (size_t i = 0; i < net.params().size(); ++i) names.push_back(net.params()[i].name);
  EXPECT_EQ(names, (std::vector<std::string>{"trunk/0/weight", "trunk/0/bias", "trunk/1/weight",
                                             "trunk/1/bias", "logits/weight", "logits/bias",
                                             "value/weight", "value/bias"}));
  EXPECT_EQ(net.params().find("logits/weight")->value.cols(), 8);  // on the last hidden layer
}

TEST(SharedTrunkNet, TrunkGetsBothHeadsGradients) {
  SharedTrunkActorCritic net(kObs, {16, 8}, 2);
  const nn::Matrix<float> obs = random_matrix(kObs, kBatch, 3);
  const nn::Matrix<float> logits_grad = random_matrix(kActionCount, kBatch, 4);
  const nn::Matrix<float> value_grad = random_matrix(1, kBatch, 5);
  test::expect_policy_value_gradients(net, obs, logits_grad, value_grad);
}

TEST(SharedTrunkNet, ValueGradientAloneReachesTheTrunkButNotTheLogitsHead) {
  SharedTrunkActorCritic net(kObs, {16, 8}, 6);
  const nn::Matrix<float> obs = random_matrix(kObs, kBatch, 7);
  net.params().zero_grad();
  net.forward(obs);
  net.backward(nn::Matrix<float>::Zero(kActionCount, kBatch), random_matrix(1, kBatch, 8));
  EXPECT_GT(net.params().find("trunk/0/weight")->grad.norm(), 0.0f);
  EXPECT_EQ(net.params().find("logits/weight")->grad.norm(), 0.0f);
  EXPECT_GT(net.params().find("value/weight")->grad.norm(), 0.0f);
}

TEST(SharedTrunkNet, AnActingCopySharesTheWeights) {
  SharedTrunkActorCritic net(kObs, {16, 8}, 9);
  const auto copy = net.share_parameters();
  const nn::Matrix<float> obs = random_matrix(kObs, kBatch, 10);
  const nn::Matrix<float> logits = net.forward(obs).logits;
  const nn::Matrix<float> values = net.forward_values(obs);
  EXPECT_EQ(nn::Matrix<float>(copy->forward_logits(obs)), logits);
  EXPECT_EQ(nn::Matrix<float>(copy->forward_values(obs)), values);
  net.params().find("logits/bias")->value.array() += 1.0f;  // visible through the copy
  const nn::Matrix<float> shifted = logits.array() + 1.0f;
  EXPECT_TRUE(nn::Matrix<float>(copy->forward_logits(obs)).isApprox(shifted, 1e-5f));
}

// nn.precision = bf16 reaches the network and its copies: at a training batch (more than
// nn::kFp32MaxBatch columns) a copy from share_parameters() gives the bf16 net's bits, which
// differ from those of an f32 net with the same weights, and so do the weight gradients.
TEST(SharedTrunkNet, Bf16ReachesTheNetAndItsCopies) {
  if (!nn::detected_cpu_features().bf16_usable()) {
    GTEST_SKIP() << "this CPU cannot run bf16 (" << nn::detected_cpu_features().isa() << ")";
  }
  constexpr nn::Index kTrainBatch = 64;
  SharedTrunkActorCritic f32(kObs, {64, 32}, 11);
  SharedTrunkActorCritic bf16(kObs, {64, 32}, 11, nn::Precision::kBf16);
  const auto copy = bf16.share_parameters();
  const nn::Matrix<float> obs = random_matrix(kObs, kTrainBatch, 12);
  const PolicyValue want = f32.forward(obs);
  const nn::Matrix<float> want_logits = want.logits, want_values = want.values;
  const PolicyValue got = bf16.forward(obs);
  const nn::Matrix<float> logits = got.logits, values = got.values;
  EXPECT_EQ(nn::Matrix<float>(copy->forward_logits(obs)), logits);
  EXPECT_EQ(nn::Matrix<float>(copy->forward_values(obs)), values);
  EXPECT_NE(logits, want_logits);
  EXPECT_NE(values, want_values);
  EXPECT_TRUE(values.isApprox(want_values, 0.05f));

  const nn::Matrix<float> logits_grad = random_matrix(kActionCount, kTrainBatch, 13);
  const nn::Matrix<float> value_grad = random_matrix(1, kTrainBatch, 14);
  for (SharedTrunkActorCritic* net : {&f32, &bf16}) {
    net->params().zero_grad();
    net->forward(obs);
    net->backward(logits_grad, value_grad);
  }
  for (const char* tensor : {"trunk/0/weight", "trunk/1/weight", "logits/weight", "value/weight"}) {
    EXPECT_NE(bf16.params().find(tensor)->grad, f32.params().find(tensor)->grad) << tensor;
  }
}

}  // namespace
}  // namespace uavmarl
