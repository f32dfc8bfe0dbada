// How the algorithms use core/nn, end to end: an actor and a critic in one parameter set,
// an A2C/PPO-style loss built from the Categorical gradients, one backward pass per
// network, global-norm clipping and an Adam step; the combined gradient is checked
// against finite differences of the whole loss.
#include <gtest/gtest.h>

#include <vector>

#include "core/nn/adam.h"
#include "core/nn/categorical.h"
#include "core/nn/grad_clip.h"
#include "core/nn/mlp.h"
#include "tests/core/nn/gradient_check.h"

namespace uavmarl::nn {
namespace {

using testing::MatrixD;
using VectorD = Vector<double>;

constexpr Index kObs = 6;
constexpr Index kActions = 5;
constexpr Index kBatch = 8;
constexpr double kVfCoeff = 0.5;
constexpr double kEntropyCoeff = 0.01;
constexpr double kKlCoeff = 0.2;

struct ActorCritic {
  ParameterSet<double> params;
  Mlp<double> actor{params, "actor", MlpSpec{kObs, {16, 8}, kActions}};
  Mlp<double> critic{params, "critic", MlpSpec{kObs, {16, 8}, 1}};
  Categorical<double> dist;
  Categorical<double> old_dist;
  MatrixD obs = testing::random_matrix(kObs, kBatch, 51);
  VectorD advantages = testing::random_matrix(kBatch, 1, 52);
  MatrixD value_targets = testing::random_matrix(1, kBatch, 53);
  std::vector<int> actions = {0, 1, 2, 3, 4, 4, 1, 0};
  // Loss buffers, sized once.
  MatrixD logits_grad = MatrixD::Zero(kActions, kBatch);
  MatrixD value_grad = MatrixD::Zero(1, kBatch);
  VectorD logp = VectorD::Zero(kBatch);
  VectorD entropy = VectorD::Zero(kBatch);
  VectorD kl = VectorD::Zero(kBatch);
  VectorD coeff = VectorD::Zero(kBatch);

  ActorCritic() {
    Rng rng(50);
    actor.init_normc(rng, 1.0, 0.5);
    critic.init_normc(rng, 1.0, 1.0);
    old_dist.set_logits(testing::random_matrix(kActions, kBatch, 54, 0.3));
  }

  // mean(-A logp) + vf mean((V - V_t)^2) / 2 - ent mean(H) + kl mean(KL(old || new)).
  double loss() {
    dist.set_logits(actor.forward(obs));
    dist.log_prob(actions, logp);
    dist.entropy(entropy);
    dist.kl_from(old_dist, kl);
    const MatrixD error = critic.forward(obs) - value_targets;
    return (-advantages.dot(logp) + kVfCoeff * 0.5 * error.squaredNorm() -
            kEntropyCoeff * entropy.sum() + kKlCoeff * kl.sum()) /
           kBatch;
  }

  void backward() {
    params.zero_grad();
    loss();
    const double n = kBatch;
    logits_grad.setZero();
    coeff = -advantages / n;  // dL/dlogp per sample
    dist.add_log_prob_grad(actions, coeff, logits_grad);
    coeff.setConstant(-kEntropyCoeff / n);  // dL/dH
    dist.add_entropy_grad(coeff, logits_grad);
    coeff.setConstant(kKlCoeff / n);  // dL/dKL
    dist.add_kl_grad(old_dist, coeff, logits_grad);
    value_grad = kVfCoeff * (critic.output() - value_targets) / n;  // dL/dV
    actor.backward(logits_grad);
    critic.backward(value_grad);
  }
};

TEST(ActorCritic, LossGradientMatchesFiniteDifferences) {
  ActorCritic net;
  net.backward();
  for (std::size_t i = 0; i < net.params.size(); ++i) {
    const MatrixD analytic = net.params[i].grad;
    testing::expect_gradient([&] { return net.loss(); }, net.params[i].value, analytic,
                             net.params[i].name.c_str());
  }
}

TEST(ActorCritic, ClippedAdamStepsLowerTheLoss) {
  ActorCritic net;
  Adam<double> adam(net.params);
  const double before = net.loss();
  for (int step = 0; step < 20; ++step) {
    net.backward();
    clip_by_global_norm(net.params, 0.5);
    adam.step(1e-2);
  }
  EXPECT_LT(net.loss(), before);
}

}  // namespace
}  // namespace uavmarl::nn
