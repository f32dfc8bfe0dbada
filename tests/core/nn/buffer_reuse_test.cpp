// The "no allocation in the hot path" promise, checked without replacing operator new:
// every buffer a forward or backward pass writes keeps its address across repeated
// passes, and across a smaller batch in between (an acting batch of 8 between training
// batches of 128), so nothing was reallocated.
#include <gtest/gtest.h>

#include <vector>

#include "core/nn/adam.h"
#include "core/nn/categorical.h"
#include "core/nn/grad_clip.h"
#include "core/nn/lstm.h"
#include "core/nn/mlp.h"

namespace uavmarl::nn {
namespace {

std::vector<const void*> mlp_buffers(const Mlp<float>& net) {
  std::vector<const void*> pointers;
  for (std::size_t i = 0; i < net.num_layers(); ++i) {
    pointers.push_back(net.layer(i).output().data());
    pointers.push_back(net.layer(i).input_grad().data());
    pointers.push_back(net.layer(i).weight().grad.data());
  }
  return pointers;
}

TEST(BufferReuse, MlpTrainingStepKeepsEveryBuffer) {
  ParameterSet<float> params;
  Mlp<float> actor(params, "actor", MlpSpec{48, {64, 32}, 5});
  Mlp<float> critic(params, "critic", MlpSpec{48, {64, 32}, 1});
  Rng rng(1);
  actor.init_normc(rng, 1.0f, 0.01f);
  critic.init_normc(rng, 1.0f, 1.0f);
  Adam<float> adam(params);
  Categorical<float> dist;
  const Matrix<float> obs = Matrix<float>::Random(48, 128);
  Matrix<float> logits_grad(5, 128);
  const Matrix<float> value_grad = Matrix<float>::Random(1, 128);
  const Vector<float> coeff = Vector<float>::Constant(128, 1.0f / 128);
  std::vector<int> actions(128, 2);

  const auto train_step = [&](Index batch) {
    params.zero_grad();
    actor.forward(obs.leftCols(batch));
    critic.forward(obs.leftCols(batch));
    dist.set_logits(actor.output());
    auto grad = logits_grad.leftCols(batch);
    grad.setZero();
    dist.add_log_prob_grad(std::span<const int>(actions).first(batch), coeff.head(batch), grad);
    actor.backward(grad);
    critic.backward(value_grad.leftCols(batch));
    clip_by_global_norm(params, 40.0);
    adam.step(3e-4);
  };
  train_step(128);
  const std::vector<const void*> actor_before = mlp_buffers(actor);
  const std::vector<const void*> critic_before = mlp_buffers(critic);
  const void* probs_before = dist.probs().data();
  const void* moment_before = adam.exp_avg(0).data();
  for (const Index batch : {128, 8, 128, 100, 128}) {
    train_step(batch);
    EXPECT_EQ(mlp_buffers(actor), actor_before) << "batch " << batch;
    EXPECT_EQ(mlp_buffers(critic), critic_before) << "batch " << batch;
    EXPECT_EQ(dist.probs().data(), probs_before);
    EXPECT_EQ(adam.exp_avg(0).data(), moment_before);
  }
}

TEST(BufferReuse, LstmSequenceAndStepKeepEveryBuffer) {
  ParameterSet<float> params;
  Lstm<float> lstm(params, "lstm", 16, 32, true);
  Rng rng(2);
  lstm.init_pytorch_default(rng);
  const Matrix<float> x = Matrix<float>::Random(16, 20 * 4);
  const Matrix<float> h0 = Matrix<float>::Zero(32, 4);
  const Matrix<float> dy = Matrix<float>::Random(32, 20 * 4);
  std::vector<std::uint8_t> mask(80, 1);
  mask[79] = 0;
  Matrix<float> h = Matrix<float>::Zero(32, 4);
  Matrix<float> c = Matrix<float>::Zero(32, 4);

  const auto pass = [&] {
    lstm.forward(x, h0, h0, mask);
    lstm.backward(dy);
    lstm.step(x.leftCols(4), h, c, h, c);
  };
  pass();
  const std::vector<const void*> before = {lstm.output().data(), lstm.input_grad().data(),
                                           lstm.initial_h_grad().data(), lstm.final_c().data()};
  for (int i = 0; i < 3; ++i) {
    pass();
    const std::vector<const void*> after = {lstm.output().data(), lstm.input_grad().data(),
                                            lstm.initial_h_grad().data(), lstm.final_c().data()};
    EXPECT_EQ(after, before);
  }
}

}  // namespace
}  // namespace uavmarl::nn
