#include "core/bench/nn_bench.h"

#include <chrono>

#include "core/env/env.h"
#include "core/env/rng.h"
#include "core/nn/adam.h"
#include "core/nn/categorical.h"
#include "core/nn/gemm.h"
#include "core/nn/init.h"
#include "core/nn/mlp.h"
#include "core/nn/parameter_set.h"

namespace uavmarl {
namespace {

using Clock = std::chrono::steady_clock;

// Runs FN repeatedly for about SECONDS; returns calls per second.
template <class Fn>
double rate(double seconds, Fn&& fn) {
  fn();  // warm-up
  int64_t calls = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  do {
    for (int k = 0; k < 16; ++k) fn();
    calls += 16;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < seconds);
  return calls / elapsed;
}

// The matrix products of one SGD step of one MLP: per layer, forward W X, backward
// dW = G X^T and (but for the first layer) dX = W^T G. The grads are overwritten by the
// forward product: only the timing matters here.
struct ProductShapes {
  std::vector<nn::Matrix<float>> weights, inputs, grads, weight_grads, input_grads;
  ProductShapes(int inputs_size, const std::vector<int>& hidden, int outputs, int batch, Rng& rng) {
    std::vector<int> sizes = {inputs_size};
    sizes.insert(sizes.end(), hidden.begin(), hidden.end());
    sizes.push_back(outputs);
    for (size_t l = 0; l + 1 < sizes.size(); ++l) {
      weights.emplace_back(sizes[l + 1], sizes[l]);
      inputs.emplace_back(sizes[l], batch);
      grads.emplace_back(sizes[l + 1], batch);
      weight_grads.emplace_back(sizes[l + 1], sizes[l]);
      input_grads.emplace_back(sizes[l], batch);
      nn::fill_normal<float>(rng, weights.back());
      nn::fill_normal<float>(rng, inputs.back());
      nn::fill_normal<float>(rng, grads.back());
    }
  }
  // Through the layers' own product kernel (nn/gemm.h), so the ratio isolates everything
  // else a training step does.
  void run() {
    using nn::Op;
    for (size_t l = 0; l < weights.size(); ++l) {
      grads[l].setZero();
      nn::add_product<float>(weights[l], Op::kPlain, inputs[l], Op::kPlain, grads[l]);
      weight_grads[l].setZero();
      nn::add_product<float>(grads[l], Op::kPlain, inputs[l], Op::kTransposed, weight_grads[l]);
      if (l > 0) {
        input_grads[l].setZero();
        nn::add_product<float>(weights[l], Op::kTransposed, grads[l], Op::kPlain, input_grads[l]);
      }
    }
  }
};

}  // namespace

std::vector<BenchRow> bench_nn(const NnBenchOptions& o) {
  Rng rng(2024);
  nn::ParameterSet<float> params;
  nn::Mlp<float> actor(params, "actor",
                       nn::MlpSpec::tanh_net(o.observation_size, o.hidden, kActionCount));
  nn::Mlp<float> critic(params, "critic", nn::MlpSpec::tanh_net(o.observation_size, o.hidden, 1));
  actor.init_normc(rng, 1.0f, 0.01f);
  critic.init_normc(rng, 1.0f, 1.0f);
  nn::Adam<float> adam(params);
  nn::Matrix<float> obs(o.observation_size, o.minibatch), logits_grad(kActionCount, o.minibatch),
      value_grad(1, o.minibatch);
  nn::fill_normal<float>(rng, obs);
  nn::fill_normal<float>(rng, logits_grad);
  nn::fill_normal<float>(rng, value_grad);
  logits_grad *= 1e-3f;
  value_grad *= 1e-3f;
  auto sgd_step = [&] {
    params.zero_grad();
    actor.forward(obs);
    actor.backward(logits_grad);
    critic.forward(obs);
    critic.backward(value_grad);
    adam.step(1e-5);
  };
  ProductShapes actor_products(o.observation_size, o.hidden, 5, o.minibatch, rng);
  ProductShapes critic_products(o.observation_size, o.hidden, 1, o.minibatch, rng);
  auto products = [&] {
    actor_products.run();
    critic_products.run();
  };

  nn::Mlp<float> acting = actor.share_parameters();
  nn::Matrix<float> acting_obs(o.observation_size, o.acting_batch);
  nn::fill_normal<float>(rng, acting_obs);
  nn::Categorical<float> distribution;
  std::vector<int> actions(o.acting_batch);
  auto act = [&] {
    distribution.set_logits(acting.forward(acting_obs));
    distribution.argmax(actions);
  };

  // Interleave the repeats, so drift in the machine's speed hits every figure alike.
  std::vector<double> sgd, ceiling, acting_us;
  for (int r = 0; r < o.repeats; ++r) {
    sgd.push_back(rate(o.seconds_per_repeat, sgd_step) * o.minibatch);
    ceiling.push_back(rate(o.seconds_per_repeat, products) * o.minibatch);
    acting_us.push_back(1e6 / rate(o.seconds_per_repeat / 2, act));
  }
  BenchRow sgd_row{"nn", "ppo_sgd", 8, 1, 0, 0, 0, 0, "samples/s", 0};
  fill_statistics(sgd_row, sgd);
  BenchRow ceiling_row{"nn", "matmul_ceiling", 8, 1, 0, 0, 0, 0, "samples/s", 1.0};
  fill_statistics(ceiling_row, ceiling);
  sgd_row.ratio = sgd_row.median / ceiling_row.median;
  BenchRow acting_row{"nn", "acting_step_8_uavs", 8, 1, 0, 0, 0, 0, "us", 0};
  fill_statistics(acting_row, acting_us);
  return {sgd_row, ceiling_row, acting_row};
}

}  // namespace uavmarl
