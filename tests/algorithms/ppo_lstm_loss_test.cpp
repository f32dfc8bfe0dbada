// The whole recurrent PPO loss (recurrent_ppo_loss.h) against finite differences in
// double, on a tiny network (3 observations, trunk 4, 3 LSTM cells) and a minibatch of
// three chunks padded to 4 steps, with non-zero initial states, some ratios clipped, one
// value error clamped, the KL penalty and the entropy bonus on: every parameter's gradient
// must match. Padded steps must not matter at all.
#include "algorithms/ppo_lstm/recurrent_ppo_loss.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/ppo/ppo_loss.h"
#include "core/env/env.h"
#include "tests/core/nn/gradient_check.h"

namespace uavmarl {
namespace {

using nn::testing::MatrixD;

constexpr int kObs = 3, kSteps = 4, kChunks = 3, kCell = 3;
constexpr int kLengths[kChunks] = {4, 2, 3};

struct LossCase {
  LstmActorCritic<double> net{kObs, {4}, kCell, 41};
  ChunkBatch<double> batch;
  RecurrentPpoLoss<double> loss;
  RecurrentLossSettings settings{0.1, 0.5, 0.7, 0.05, 0.3};

  LossCase() {
    batch.resize(kObs, kCell, kSteps, kChunks);
    batch.obs = nn::testing::random_matrix(kObs, kSteps * kChunks, 42);
    batch.h0 = nn::testing::random_matrix(kCell, kChunks, 43, 0.5);
    batch.c0 = nn::testing::random_matrix(kCell, kChunks, 44, 0.5);
    Rng rng(45);
    for (int t = 0; t < kSteps; ++t) {
      for (int s = 0; s < kChunks; ++s) batch.mask[t * kChunks + s] = t < kLengths[s];
    }
    // Old logits near the current ones, so ratios fall on both sides of the clip range.
    const MatrixD current = net.logits.forward(
        net.lstm.forward(net.trunk.forward(batch.obs), batch.h0, batch.c0, batch.mask));
    batch.old_logits =
        current + nn::testing::random_matrix(kActionCount, kSteps * kChunks, 46, 0.2);
    const MatrixD values = net.value.forward(net.lstm.output());
    nn::Categorical<double> old;
    old.set_logits(batch.old_logits);
    for (int j = 0; j < kSteps * kChunks; ++j) {
      batch.actions[j] = static_cast<int>(rng.below(kActionCount));
      batch.old_logp[j] = old.log_probs()(batch.actions[j], j);
      batch.advantages[j] = rng.uniform() * 2 - 1;
      batch.value_targets[j] = values(0, j) + (rng.uniform() - 0.5);  // errors^2 < 0.25 < clip
    }
    batch.value_targets[1] = values(0, 1) + 2.0;  // squared error 4 > vf_clip 0.5: clamped
  }

  double value() { return loss.compute(net, batch, settings).total; }
};

TEST(RecurrentPpoLoss, GradientOfEveryParameterMatchesFiniteDifferences) {
  LossCase c;
  c.net.params.zero_grad();
  const RecurrentLossTerms terms = c.loss.compute(c.net, c.batch, c.settings);
  EXPECT_EQ(terms.real_steps, 4 + 2 + 3);
  // The policy term is the mean of ppo's surrogate over the 9 real steps, some clipped.
  nn::Categorical<double> now;
  now.set_logits(c.net.logits.output());
  int clipped = 0;
  double surrogate = 0;
  for (int j = 0; j < kSteps * kChunks; ++j) {
    if (!c.batch.mask[j]) continue;
    const double logp = now.log_probs()(c.batch.actions[j], j);
    surrogate +=
        ppo_surrogate(c.batch.advantages[j], logp, c.batch.old_logp[j], c.settings.clip_param).loss;
    clipped += std::abs(std::exp(logp - c.batch.old_logp[j]) - 1) > c.settings.clip_param;
  }
  EXPECT_NEAR(terms.policy_loss, surrogate / 9, 1e-12);
  EXPECT_GT(clipped, 0);
  EXPECT_LT(clipped, 9);
  std::vector<MatrixD> analytic;
  for (size_t i = 0; i < c.net.params.size(); ++i) analytic.push_back(c.net.params[i].grad);
  const auto loss = [&] { return c.value(); };
  for (size_t i = 0; i < c.net.params.size(); ++i) {
    nn::testing::expect_gradient(loss, c.net.params[i].value, analytic[i],
                                 c.net.params[i].name.c_str());
  }
}

TEST(RecurrentPpoLoss, IsTheMeanOverRealStepsAndIgnoresPadding) {
  LossCase c;
  c.net.params.zero_grad();
  const RecurrentLossTerms before = c.loss.compute(c.net, c.batch, c.settings);
  std::vector<MatrixD> grads;
  for (size_t i = 0; i < c.net.params.size(); ++i) grads.push_back(c.net.params[i].grad);
  // Anything at a padded step: observations, actions, targets, advantages.
  for (int t = 0; t < kSteps; ++t) {
    for (int s = 0; s < kChunks; ++s) {
      const int j = t * kChunks + s;
      if (c.batch.mask[j]) continue;
      c.batch.obs.col(j).setConstant(7.0);
      c.batch.old_logits.col(j).setConstant(-3.0);
      c.batch.actions[j] = 4;
      c.batch.old_logp[j] = -9.0;
      c.batch.advantages[j] = 100.0;
      c.batch.value_targets[j] = -100.0;
    }
  }
  c.net.params.zero_grad();
  const RecurrentLossTerms after = c.loss.compute(c.net, c.batch, c.settings);
  EXPECT_EQ(before.total, after.total);
  EXPECT_EQ(before.kl, after.kl);
  EXPECT_EQ(before.entropy, after.entropy);
  for (size_t i = 0; i < c.net.params.size(); ++i) {
    EXPECT_EQ(grads[i], c.net.params[i].grad) << c.net.params[i].name;
  }
}

// The chunks FIRST .. FIRST + COUNT - 1 of BATCH as a batch of their own (time-major).
ChunkBatch<double> chunk_slice(const ChunkBatch<double>& batch, int first, int count) {
  ChunkBatch<double> part;
  part.resize(kObs, kCell, kSteps, count);
  for (int s = 0; s < count; ++s) {
    part.h0.col(s) = batch.h0.col(first + s);
    part.c0.col(s) = batch.c0.col(first + s);
    for (int t = 0; t < kSteps; ++t) {
      const int from = t * kChunks + first + s, to = t * count + s;
      part.obs.col(to) = batch.obs.col(from);
      part.old_logits.col(to) = batch.old_logits.col(from);
      part.mask[to] = batch.mask[from];
      part.actions[to] = batch.actions[from];
      part.old_logp[to] = batch.old_logp[from];
      part.advantages[to] = batch.advantages[from];
      part.value_targets[to] = batch.value_targets[from];
    }
  }
  return part;
}

// ppo-lstm's minibatch shards: the parts' losses, each a mean over the whole minibatch's
// real steps, and their gradients sum to the whole minibatch's (up to rounding).
TEST(RecurrentPpoLoss, PartsOfAMinibatchSumToTheWhole) {
  LossCase c;
  c.net.params.zero_grad();
  const RecurrentLossTerms whole = c.loss.compute(c.net, c.batch, c.settings);
  std::vector<MatrixD> grads;
  for (size_t i = 0; i < c.net.params.size(); ++i) grads.push_back(c.net.params[i].grad);
  const ChunkBatch<double> first = chunk_slice(c.batch, 0, 1);
  const ChunkBatch<double> rest = chunk_slice(c.batch, 1, 2);
  c.net.params.zero_grad();  // compute() adds: the two parts' gradients land in one sum
  const RecurrentLossTerms a = c.loss.compute(c.net, first, c.settings, whole.real_steps);
  const RecurrentLossTerms b = c.loss.compute(c.net, rest, c.settings, whole.real_steps);
  EXPECT_EQ(a.real_steps + b.real_steps, whole.real_steps);
  EXPECT_NEAR(a.total + b.total, whole.total, 1e-12);
  EXPECT_NEAR(a.policy_loss + b.policy_loss, whole.policy_loss, 1e-12);
  EXPECT_NEAR(a.value_loss + b.value_loss, whole.value_loss, 1e-12);
  EXPECT_NEAR(a.kl + b.kl, whole.kl, 1e-12);
  for (size_t i = 0; i < c.net.params.size(); ++i) {
    EXPECT_LT((c.net.params[i].grad - grads[i]).cwiseAbs().maxCoeff(), 1e-12)
        << c.net.params[i].name;
  }
}

}  // namespace
}  // namespace uavmarl
