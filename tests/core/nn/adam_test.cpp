#include "core/nn/adam.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "tests/core/nn/gradient_check.h"

namespace uavmarl::nn {
namespace {

// Three steps of PyTorch's Adam written out by hand (Kingma & Ba with torch's eps
// placement: p -= lr * m_hat / (sqrt(v_hat) + eps)), for one tensor of two entries.
struct Reference {
  double p[2] = {1.0, -2.0};
  double m[2] = {0, 0};
  double v[2] = {0, 0};
  int t = 0;

  void step(const double g[2], double lr) {
    ++t;
    for (int i = 0; i < 2; ++i) {
      m[i] = 0.9 * m[i] + 0.1 * g[i];
      v[i] = 0.999 * v[i] + 0.001 * g[i] * g[i];
      const double m_hat = m[i] / (1 - std::pow(0.9, t));
      const double v_hat = v[i] / (1 - std::pow(0.999, t));
      p[i] -= lr * m_hat / (std::sqrt(v_hat) + 1e-8);
    }
  }
};

constexpr double kGrads[3][2] = {{0.5, -0.25}, {0.1, 0.3}, {-0.4, 0.05}};
constexpr double kRates[3] = {0.1, 0.05, 0.2};  // set per step

template <class S>
void run_against_reference(double tolerance) {
  ParameterSet<S> params;
  Parameter<S>& w = params.add("w", 2, 1);
  w.value << S(1), S(-2);
  Adam<S> adam(params);
  Reference ref;
  for (int step = 0; step < 3; ++step) {
    w.grad << static_cast<S>(kGrads[step][0]), static_cast<S>(kGrads[step][1]);
    adam.step(kRates[step]);
    ref.step(kGrads[step], kRates[step]);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(w.value(i, 0), ref.p[i], tolerance * std::abs(ref.p[i])) << "step " << step;
      EXPECT_NEAR(adam.exp_avg(0)(i, 0), ref.m[i], tolerance * std::abs(ref.m[i]));
      EXPECT_NEAR(adam.exp_avg_sq(0)(i, 0), ref.v[i], tolerance * std::abs(ref.v[i]));
    }
  }
  EXPECT_EQ(adam.step_count(), 3);
}

TEST(Adam, DoubleMatchesTheHandComputedFirstThreeSteps) { run_against_reference<double>(1e-14); }

TEST(Adam, FloatMatchesTheHandComputedFirstThreeSteps) { run_against_reference<float>(1e-6); }

TEST(Adam, FirstStepMovesByTheLearningRateTimesTheSign) {
  // m_hat = g and v_hat = g^2 after one step: the update is lr g / (|g| + eps).
  ParameterSet<double> params;
  Parameter<double>& w = params.add("w", 1, 1);
  w.value(0, 0) = 1.0;
  w.grad(0, 0) = 0.5;
  Adam<double> adam(params);
  adam.step(0.1);
  EXPECT_NEAR(w.value(0, 0), 1.0 - 0.1 * 0.5 / (0.5 + 1e-8), 1e-15);
  EXPECT_NEAR(adam.exp_avg(0)(0, 0), 0.05, 1e-16);
  EXPECT_NEAR(adam.exp_avg_sq(0)(0, 0), 0.00025, 1e-18);
}

TEST(Adam, ZeroGradientLeavesAFreshParameterUnchanged) {
  ParameterSet<float> params;
  Parameter<float>& w = params.add("w", 3, 2);
  w.value.setConstant(0.7f);
  Adam<float> adam(params);
  adam.step(1e-3);
  EXPECT_EQ(w.value, Matrix<float>::Constant(3, 2, 0.7f));
}

TEST(Adam, KeepsSteppingItsParametersAfterTheSetMoves) {
  ParameterSet<float> params;
  Parameter<float>& w = params.add("a", 1, 1);
  Adam<float> adam(params);
  ParameterSet<float> moved = std::move(params);
  moved[0].grad(0, 0) = 1.0f;
  adam.step(0.5);
  EXPECT_NEAR(w.value(0, 0), -0.5f, 1e-6f);
  EXPECT_EQ(&adam.parameter(0), &moved[0]);
}

// Adam's update as three whole-tensor Eigen passes, the form step() had before it fused
// them into one pass over chunks: the fused pass must give these bits exactly, so that
// checkpoints and golden values stay what they were.
template <class S>
void three_pass_step(Matrix<S>& p, const Matrix<S>& g, Matrix<S>& m, Matrix<S>& v, double lr,
                     std::int64_t t) {
  const AdamOptions o;
  const double bias_correction1 = 1.0 - std::pow(o.beta1, static_cast<double>(t));
  const double bias_correction2 = 1.0 - std::pow(o.beta2, static_cast<double>(t));
  const auto lerp_weight = static_cast<S>(1.0 - o.beta1);
  const auto beta2 = static_cast<S>(o.beta2);
  const auto one_minus_beta2 = static_cast<S>(1.0 - o.beta2);
  const auto neg_step_size = static_cast<S>(-(lr / bias_correction1));
  const auto bias_correction2_sqrt = static_cast<S>(std::sqrt(bias_correction2));
  const auto eps = static_cast<S>(o.eps);
  m.array() = m.array() + lerp_weight * (g.array() - m.array());
  v.array() = v.array() * beta2 + (one_minus_beta2 * g.array()) * g.array();
  p.array() += (neg_step_size * m.array()) / (v.array().sqrt() / bias_correction2_sqrt + eps);
}

template <class S>
bool same_bits(const Matrix<S>& a, const Matrix<S>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(S)) == 0;
}

template <class S>
void fused_matches_three_passes() {
  // Sizes below, at and across the chunk length, with and without a SIMD-width tail,
  // and the paper's layers (512 x 48, 512 x 256, 5 x 128).
  const Index shapes[][2] = {{1, 1},    {5, 1},    {17, 3},    {1024, 1}, {1023, 2},
                             {1025, 3}, {512, 48}, {512, 256}, {5, 128}};
  ParameterSet<S> params;
  std::vector<Matrix<S>> p, m, v;
  int k = 0;
  for (const auto& shape : shapes) {
    Parameter<S>& w = params.add("w" + std::to_string(k++), shape[0], shape[1]);
    w.value = testing::random_matrix(shape[0], shape[1], 100 + k).cast<S>();
    p.push_back(w.value);
    m.push_back(Matrix<S>::Zero(shape[0], shape[1]));
    v.push_back(Matrix<S>::Zero(shape[0], shape[1]));
  }
  Adam<S> adam(params);
  for (int step = 1; step <= 4; ++step) {
    for (std::size_t i = 0; i < params.size(); ++i) {
      params[i].grad =
          testing::random_matrix(params[i].grad.rows(), params[i].grad.cols(), 7 * step + i, 0.1)
              .template cast<S>();
      three_pass_step<S>(p[i], params[i].grad, m[i], v[i], 1e-3 * step, step);
    }
    adam.step(1e-3 * step);
    for (std::size_t i = 0; i < params.size(); ++i) {
      ASSERT_TRUE(same_bits(params[i].value, p[i])) << params[i].name << " step " << step;
      ASSERT_TRUE(same_bits(adam.exp_avg(i), m[i])) << params[i].name << " step " << step;
      ASSERT_TRUE(same_bits(adam.exp_avg_sq(i), v[i])) << params[i].name << " step " << step;
    }
  }
}

TEST(Adam, FusedPassGivesTheBitsOfThreeWholeTensorPassesFloat) {
  fused_matches_three_passes<float>();
}

TEST(Adam, FusedPassGivesTheBitsOfThreeWholeTensorPassesDouble) {
  fused_matches_three_passes<double>();
}

}  // namespace
}  // namespace uavmarl::nn
