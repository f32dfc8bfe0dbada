#include "core/bench/nn_bench.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/env/env.h"
#include "core/nn/adam.h"
#include "core/nn/categorical.h"
#include "core/nn/gemm.h"
#include "core/nn/init.h"
#include "core/nn/mlp.h"
#include "core/nn/parameter_set.h"
#include "core/random/rng.h"

namespace uavmarl {
namespace {

using Clock = std::chrono::steady_clock;
using nn::Precision;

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

// Who multiplies: our fp32 kernel (nn/gemm.h, what the layers run in fp32), oneDNN's fp32
// matmul (the library to measure ours against), or oneDNN's bf16 matmul (what the layers
// run in bf16, on operands already converted: the best bf16 product this build has).
enum class Kernel { kOursF32, kOnednnF32, kBf16 };

Kernel kernel_of(Precision p) {
  switch (p) {
    case Precision::kBf16:
      return Kernel::kBf16;
    case Precision::kF32Onednn:
      return Kernel::kOnednnF32;
    case Precision::kF32:
      break;
  }
  return Kernel::kOursF32;
}

// C += op(A) op(B) by KERNEL, which reads the fp32 operands or their bf16 copies.
struct KernelProduct {
  Kernel kernel;
  template <class Bf16A, class Bf16B>
  void operator()(const nn::Matrix<float>& a, const Bf16A& a16, nn::Op op_a,
                  const nn::Matrix<float>& b, const Bf16B& b16, nn::Op op_b,
                  nn::Matrix<float>& c) const {
    switch (kernel) {
      case Kernel::kOursF32:
        nn::add_product<float>(a, op_a, b, op_b, c);
        break;
      case Kernel::kOnednnF32:
        nn::add_product_onednn_f32(a, op_a, b, op_b, c);
        break;
      case Kernel::kBf16:
        nn::add_product_bf16(a16, op_a, b16, op_b, c);
        break;
    }
  }
};

// The matrix products of one SGD step of one MLP: per layer, forward W X, backward
// dW = G X^T and (but for the first layer) dX = W^T G. The grads are overwritten by the
// forward product: only the timing matters here. In bf16 the operands are converted
// once, beforehand: the ceiling is the matrix unit's, conversions excluded.
struct ProductShapes {
  std::vector<nn::Matrix<float>> weights, inputs, grads, weight_grads, input_grads;
  std::vector<nn::Bf16Matrix> weights16, inputs16, grads16;
  Kernel kernel;
  ProductShapes(int inputs_size, const std::vector<int>& hidden, int outputs, int batch, Rng& rng,
                Kernel k)
      : kernel(k) {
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
      weights16.emplace_back().assign(weights.back());
      inputs16.emplace_back().assign(inputs.back());
      grads16.emplace_back().assign(grads.back());
    }
  }
  // Through the layers' own product kernels (nn/gemm.h), so the ratio isolates everything
  // else a training step does; or through oneDNN's fp32 products, the library's ceiling.
  void run() {
    using nn::Op;
    const KernelProduct product{kernel};
    for (size_t l = 0; l < weights.size(); ++l) {
      grads[l].setZero();
      weight_grads[l].setZero();
      if (l > 0) input_grads[l].setZero();
      product(weights[l], weights16[l], Op::kPlain, inputs[l], inputs16[l], Op::kPlain, grads[l]);
      product(grads[l], grads16[l], Op::kPlain, inputs[l], inputs16[l], Op::kTransposed,
              weight_grads[l]);
      if (l > 0) {
        product(weights[l], weights16[l], Op::kTransposed, grads[l], grads16[l], Op::kPlain,
                input_grads[l]);
      }
    }
  }
  // The forward product of the first layer alone (the 512 -> 256 layer of layer_product).
  void run_first_forward() {
    grads[0].setZero();
    KernelProduct{kernel}(weights[0], weights16[0], nn::Op::kPlain, inputs[0], inputs16[0],
                          nn::Op::kPlain, grads[0]);
  }
};

// PPO's learner on one thread: actor and critic, one Adam over both.
struct Learner {
  nn::ParameterSet<float> params;
  nn::Mlp<float> actor, critic;
  nn::Adam<float> adam;
  nn::Matrix<float> obs, logits_grad, value_grad;

  Learner(const NnBenchOptions& o, Precision p, uint64_t seed)
      : actor(params, "actor",
              nn::MlpSpec::tanh_net(o.observation_size, o.hidden, kActionCount, p)),
        critic(params, "critic", nn::MlpSpec::tanh_net(o.observation_size, o.hidden, 1, p)),
        adam(params),
        obs(o.observation_size, o.minibatch),
        logits_grad(kActionCount, o.minibatch),
        value_grad(1, o.minibatch) {
    Rng rng(seed);
    actor.init_normc(rng, 1.0f, 0.01f);
    critic.init_normc(rng, 1.0f, 1.0f);
    nn::fill_normal<float>(rng, obs);
    nn::fill_normal<float>(rng, logits_grad);
    nn::fill_normal<float>(rng, value_grad);
    logits_grad *= 1e-3f;
    value_grad *= 1e-3f;
  }
  void sgd_step() {
    params.zero_grad();
    actor.forward(obs);
    actor.backward(logits_grad);
    critic.forward(obs);
    critic.backward(value_grad);
    adam.step(1e-5);
  }
};

// The products of one SGD step of actor and critic, and the 512 -> 256 layer's forward
// product alone, by one kernel, with their rates per repeat.
struct KernelBench {
  ProductShapes actor, critic, layer;
  std::vector<double> ceiling, gflops;  // samples/s of the SGD step's products; GFLOP/s
  KernelBench(const NnBenchOptions& o, Kernel kernel, Rng& rng)
      : actor(o.observation_size, o.hidden, kActionCount, o.minibatch, rng, kernel),
        critic(o.observation_size, o.hidden, 1, o.minibatch, rng, kernel),
        layer(512, {}, 256, o.minibatch, rng, kernel) {}
  void measure(const NnBenchOptions& o) {
    const double s = o.seconds_per_repeat;
    ceiling.push_back(rate(s,
                           [&] {
                             actor.run();
                             critic.run();
                           }) *
                      o.minibatch);
    // 2 x 256 x 512 x batch flops.
    gflops.push_back(rate(s / 2, [&] { layer.run_first_forward(); }) * 2.0 * 256 * 512 *
                     o.minibatch * 1e-9);
  }
};

// Every figure of one precision, measured once per repeat.
struct PrecisionBench {
  Precision precision;
  std::string suffix;
  Learner learner;
  std::vector<std::unique_ptr<Learner>> replicas;  // one per thread
  KernelBench ours;
  // f32: oneDNN's fp32 matmul on the same shapes, the library product ours must match.
  // f32_onednn and bf16: none, since their products are oneDNN's already.
  std::unique_ptr<KernelBench> library;
  nn::Mlp<float> acting;
  nn::Matrix<float> acting_obs;
  nn::Categorical<float> distribution;
  std::vector<int> actions;
  std::vector<double> sgd, sgd_all, acting_us, adam_us;

  PrecisionBench(const NnBenchOptions& o, Precision p, Rng& rng)
      : precision(p),
        suffix(std::string("_") + nn::precision_name(p)),
        learner(o, p, 2024),
        ours(o, kernel_of(p), rng),
        library(p == Precision::kF32 ? std::make_unique<KernelBench>(o, Kernel::kOnednnF32, rng)
                                     : nullptr),
        acting(learner.actor.share_parameters()),
        acting_obs(o.observation_size, o.acting_batch),
        actions(o.acting_batch) {
    nn::fill_normal<float>(rng, acting_obs);
    for (int t = 0; t < (o.threads > 1 ? o.threads : 0); ++t) {
      replicas.push_back(std::make_unique<Learner>(o, p, 2024 + t));
    }
  }

  void measure(const NnBenchOptions& o, tbb::task_arena& arena) {
    const double s = o.seconds_per_repeat;
    sgd.push_back(rate(s, [&] { learner.sgd_step(); }) * o.minibatch);
    if (!replicas.empty()) {
      const int n = static_cast<int>(replicas.size());
      sgd_all.push_back(arena.execute([&] {
        return rate(s, [&] {
          tbb::parallel_for(
              0, n, [&](int t) { replicas[t]->sgd_step(); }, tbb::static_partitioner());
        });
      }) * o.minibatch * n);
    }
    ours.measure(o);
    if (library) library->measure(o);
    // The optimizer's step alone, over the actor's and critic's fp32 parameters, gradients
    // and moments (the same work in both precisions): memory traffic, not arithmetic.
    adam_us.push_back(1e6 / rate(s / 2, [&] { learner.adam.step(1e-5); }));
    acting_us.push_back(1e6 / rate(s / 2, [&] {
                          distribution.set_logits(acting.forward(acting_obs));
                          distribution.argmax(actions);
                        }));
  }

  // Every ratio of the products and of SGD is a share of the best product measured in this
  // precision: the faster of ours and the library's, median against median.
  void rows(const NnBenchOptions& o, std::vector<BenchRow>& out) const {
    BenchRow ceiling_row{"nn", "matmul_ceiling" + suffix, 8, 1, 0, 0, 0, 0, "samples/s", 0};
    fill_statistics(ceiling_row, ours.ceiling);
    BenchRow gflops_row{"nn", "matmul_512x256" + suffix, 8, 1, 0, 0, 0, 0, "GFLOP/s", 0};
    fill_statistics(gflops_row, ours.gflops);
    BenchRow library_ceiling{"nn", "matmul_ceiling_onednn" + suffix, 8, 1, 0, 0, 0, 0, "samples/s",
                             0};
    BenchRow library_gflops{"nn", "matmul_512x256_onednn" + suffix, 8, 1, 0, 0, 0, 0, "GFLOP/s", 0};
    double best_ceiling = ceiling_row.median, best_gflops = gflops_row.median;
    if (library) {
      fill_statistics(library_ceiling, library->ceiling);
      fill_statistics(library_gflops, library->gflops);
      best_ceiling = std::max(best_ceiling, library_ceiling.median);
      best_gflops = std::max(best_gflops, library_gflops.median);
    }
    BenchRow sgd_row{"nn", "ppo_sgd" + suffix, 8, 1, 0, 0, 0, 0, "samples/s", 0};
    fill_statistics(sgd_row, sgd);
    sgd_row.ratio = sgd_row.median / best_ceiling;
    out.push_back(sgd_row);
    if (!sgd_all.empty()) {
      // Ratio: to the one-thread best ceiling times the threads.
      BenchRow all{"nn", "ppo_sgd" + suffix, 8, o.threads, 0, 0, 0, 0, "samples/s", 0};
      fill_statistics(all, sgd_all);
      all.ratio = all.median / (best_ceiling * o.threads);
      out.push_back(all);
    }
    ceiling_row.ratio = ceiling_row.median / best_ceiling;
    out.push_back(ceiling_row);
    gflops_row.ratio = gflops_row.median / best_gflops;
    out.push_back(gflops_row);
    if (library) {
      library_ceiling.ratio = library_ceiling.median / best_ceiling;
      out.push_back(library_ceiling);
      library_gflops.ratio = library_gflops.median / best_gflops;
      out.push_back(library_gflops);
    }
    // Ratio: the share of one SGD step (its median) that the Adam step takes.
    BenchRow adam_row{"nn", "adam_step" + suffix, 8, 1, 0, 0, 0, 0, "us", 0};
    fill_statistics(adam_row, adam_us);
    adam_row.ratio = adam_row.median * 1e-6 / (o.minibatch / sgd_row.median);
    out.push_back(adam_row);
    BenchRow acting_row{"nn", "acting_step_8_uavs" + suffix, 8, 1, 0, 0, 0, 0, "us", 0};
    fill_statistics(acting_row, acting_us);
    out.push_back(acting_row);
  }
};

}  // namespace

std::vector<Precision> supported_precisions(const nn::CpuFeatures& features) {
  std::vector<Precision> precisions = {Precision::kF32, Precision::kF32Onednn};
  if (features.bf16_usable()) precisions.push_back(Precision::kBf16);
  return precisions;
}

std::vector<BenchRow> bench_nn(const NnBenchOptions& o) {
  Rng rng(2024);
  std::vector<std::unique_ptr<PrecisionBench>> benches;
  for (Precision p : o.precisions) benches.push_back(std::make_unique<PrecisionBench>(o, p, rng));
  tbb::task_arena arena(o.threads > 1 ? o.threads : 1);
  // Interleave the repeats and the precisions, so drift in the machine's speed hits every
  // figure alike.
  for (int r = 0; r < o.repeats; ++r) {
    for (auto& bench : benches) bench->measure(o, arena);
  }
  std::vector<BenchRow> rows;
  for (const auto& bench : benches) bench->rows(o, rows);
  // Per repeat, each other precision's one-thread SGD over f32's (measured side by side),
  // then the median; for bf16 also the bound its fp32 optimizer state leaves.
  const PrecisionBench* f32 = nullptr;
  for (const auto& bench : benches) {
    if (bench->precision == Precision::kF32) f32 = bench.get();
  }
  for (const auto& bench : benches) {
    if (f32 == nullptr || bench.get() == f32) continue;
    std::vector<double> ratios;
    for (int r = 0; r < o.repeats; ++r) ratios.push_back(bench->sgd[r] / f32->sgd[r]);
    BenchRow ratio{"nn", "ppo_sgd" + bench->suffix + "_over_f32", 8, 1, 0, 0, 0, 0, "x", 0};
    fill_statistics(ratio, ratios);
    ratio.ratio = ratio.median;
    rows.push_back(ratio);
    if (bench->precision != Precision::kBf16) continue;
    // What bf16 SGD could reach over f32 if nothing but its matrix products and the Adam
    // step over fp32 state (which the mixed-precision rule keeps) took time.
    std::vector<double> bounds;
    for (int r = 0; r < o.repeats; ++r) {
      const double floor_s = o.minibatch / bench->ours.ceiling[r] + bench->adam_us[r] * 1e-6;
      bounds.push_back((o.minibatch / floor_s) / f32->sgd[r]);
    }
    BenchRow bound{"nn", "ppo_sgd_bf16_bound_over_f32", 8, 1, 0, 0, 0, 0, "x", 0};
    fill_statistics(bound, bounds);
    bound.ratio = bound.median;
    rows.push_back(bound);
  }
  return rows;
}

}  // namespace uavmarl
