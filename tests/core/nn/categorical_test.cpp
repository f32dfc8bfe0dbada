#include "core/nn/categorical.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/core/nn/gradient_check.h"

namespace uavmarl::nn {
namespace {

using testing::MatrixD;
using VectorD = Vector<double>;

// Column 0: p = (1, 2, 3) / 6 (logits log 1, log 2, log 3 shifted by 7).
// Column 1: uniform. Column 2: huge logits, to exercise the max shift.
MatrixD hand_logits() {
  MatrixD z(3, 3);
  z << 7.0, 0.0, 1000.0,              //
      7.0 + std::log(2.0), 0.0, 0.0,  //
      7.0 + std::log(3.0), 0.0, 999.0;
  return z;
}

TEST(Categorical, ValuesMatchHandComputedNumbers) {
  Categorical<double> dist;
  dist.set_logits(hand_logits());
  EXPECT_NEAR(dist.probs()(0, 0), 1.0 / 6, 1e-15);
  EXPECT_NEAR(dist.probs()(2, 0), 0.5, 1e-15);
  EXPECT_NEAR(dist.probs()(1, 1), 1.0 / 3, 1e-15);

  VectorD logp(3);
  dist.log_prob(std::vector<int>{1, 2, 1}, logp);
  EXPECT_NEAR(logp(0), std::log(2.0 / 6), 1e-14);
  EXPECT_NEAR(logp(1), -std::log(3.0), 1e-14);
  const double log_sum_2 = 1000.0 + std::log(1 + std::exp(-1000.0) + std::exp(-1.0));
  EXPECT_NEAR(logp(2), 0.0 - log_sum_2, 1e-12);

  VectorD entropy(3);
  dist.entropy(entropy);
  const double h0 =
      -(1.0 / 6 * std::log(1.0 / 6) + 2.0 / 6 * std::log(2.0 / 6) + 0.5 * std::log(0.5));
  EXPECT_NEAR(entropy(0), h0, 1e-14);
  EXPECT_NEAR(entropy(1), std::log(3.0), 1e-14);
  EXPECT_TRUE(std::isfinite(entropy(2)));

  Categorical<double> uniform;
  uniform.set_logits(MatrixD::Zero(3, 3));
  VectorD kl(3);
  dist.kl_from(uniform, kl);  // KL(uniform || dist)
  const double kl0 =
      (std::log(1.0 / 3) * 3 - std::log(1.0 / 6) - std::log(2.0 / 6) - std::log(0.5)) / 3;
  EXPECT_NEAR(kl(0), kl0, 1e-14);
  EXPECT_NEAR(kl(1), 0.0, 1e-15);
  uniform.kl_from(dist, kl);  // KL(dist || uniform) = log 3 - H
  EXPECT_NEAR(kl(0), std::log(3.0) - h0, 1e-14);
}

TEST(Categorical, ArgmaxPicksTheLowestIndexAmongTies) {
  Categorical<float> dist;
  Matrix<float> z(3, 2);
  z << 0, 2, 1, 2, 1, 0;
  dist.set_logits(z);
  std::vector<int> actions(2);
  dist.argmax(actions);
  EXPECT_EQ(actions, (std::vector<int>{1, 0}));
}

TEST(Categorical, SampleColumnInvertsTheCdf) {
  Categorical<double> dist;
  dist.set_logits(hand_logits());
  EXPECT_EQ(dist.sample_column(0, 0.0), 0);
  EXPECT_EQ(dist.sample_column(0, 1.0 / 6 - 1e-9), 0);
  EXPECT_EQ(dist.sample_column(0, 1.0 / 6 + 1e-9), 1);
  EXPECT_EQ(dist.sample_column(0, 0.5 - 1e-9), 1);
  EXPECT_EQ(dist.sample_column(0, 0.5 + 1e-9), 2);
  EXPECT_EQ(dist.sample_column(0, std::nextafter(1.0, 0.0)), 2);
}

TEST(Categorical, SamplingFrequenciesMatchTheProbabilities) {
  constexpr Index kColumns = 2;
  constexpr int kDraws = 100000;
  Matrix<float> z(5, kColumns);
  z << 0.5f, -3.0f, 1.5f, 0.0f, -1.0f, 0.0f, 0.0f, 0.0f, 2.0f, 3.0f;
  Categorical<float> dist;
  dist.set_logits(z);
  Rng rng(2024);
  std::vector<int> actions(kColumns);
  Matrix<double> counts = Matrix<double>::Zero(5, kColumns);
  for (int draw = 0; draw < kDraws; ++draw) {
    dist.sample(rng, actions);
    for (Index b = 0; b < kColumns; ++b) counts(actions[b], b) += 1;
  }
  for (Index b = 0; b < kColumns; ++b) {
    for (Index k = 0; k < 5; ++k) {
      const double p = dist.probs()(k, b);
      const double sigma = std::sqrt(p * (1 - p) / kDraws);
      EXPECT_NEAR(counts(k, b) / kDraws, p, 5 * sigma + 1e-9) << "action " << k << " col " << b;
    }
  }
}

TEST(Categorical, SamplingIsReproducibleForASeed) {
  Categorical<float> dist;
  dist.set_logits(Matrix<float>::Zero(5, 8));
  std::vector<int> first(8);
  std::vector<int> second(8);
  Rng a(7);
  Rng b(7);
  for (int i = 0; i < 10; ++i) {
    dist.sample(a, first);
    dist.sample(b, second);
    EXPECT_EQ(first, second);
  }
}

// Gradients: L = sum_b coeff_b q_b for q = log p(a_b), H or KL(old || new).
struct GradientCase {
  MatrixD logits = testing::random_matrix(5, 4, 41, 1.5);
  MatrixD old_logits = testing::random_matrix(5, 4, 42, 1.5);
  VectorD coeff = testing::random_matrix(4, 1, 43);
  std::vector<int> actions = {0, 3, 4, 1};
  Categorical<double> dist;
  Categorical<double> old;

  GradientCase() { old.set_logits(old_logits); }

  template <class F>
  double weighted(F quantity) {
    dist.set_logits(logits);
    VectorD q(4);
    quantity(q);
    return coeff.dot(q);
  }
};

TEST(Categorical, LogProbGradientMatchesFiniteDifferences) {
  GradientCase c;
  c.dist.set_logits(c.logits);
  MatrixD grad = MatrixD::Zero(5, 4);
  c.dist.add_log_prob_grad(c.actions, c.coeff, grad);
  testing::expect_gradient(
      [&] { return c.weighted([&](VectorD& q) { c.dist.log_prob(c.actions, q); }); }, c.logits,
      grad, "log_prob");
}

TEST(Categorical, EntropyGradientMatchesFiniteDifferences) {
  GradientCase c;
  c.dist.set_logits(c.logits);
  MatrixD grad = MatrixD::Zero(5, 4);
  c.dist.add_entropy_grad(c.coeff, grad);
  testing::expect_gradient([&] { return c.weighted([&](VectorD& q) { c.dist.entropy(q); }); },
                           c.logits, grad, "entropy");
}

TEST(Categorical, KlGradientMatchesFiniteDifferences) {
  GradientCase c;
  c.dist.set_logits(c.logits);
  MatrixD grad = MatrixD::Zero(5, 4);
  c.dist.add_kl_grad(c.old, c.coeff, grad);
  testing::expect_gradient(
      [&] { return c.weighted([&](VectorD& q) { c.dist.kl_from(c.old, q); }); }, c.logits, grad,
      "kl");
}

TEST(Categorical, GradientsAccumulateIntoOneBuffer) {
  GradientCase c;
  c.dist.set_logits(c.logits);
  MatrixD each = MatrixD::Zero(5, 4);
  MatrixD all = MatrixD::Zero(5, 4);
  c.dist.add_log_prob_grad(c.actions, c.coeff, each);
  MatrixD part = MatrixD::Zero(5, 4);
  c.dist.add_entropy_grad(c.coeff, part);
  each += part;
  c.dist.add_log_prob_grad(c.actions, c.coeff, all);
  c.dist.add_entropy_grad(c.coeff, all);
  EXPECT_LT((each - all).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Categorical, BadActionsAndShapesAreRejected) {
  Categorical<float> dist;
  dist.set_logits(Matrix<float>::Zero(5, 2));
  Vector<float> out(2);
  EXPECT_THROW(dist.log_prob(std::vector<int>{0, 5}, out), std::invalid_argument);
  EXPECT_THROW(dist.log_prob(std::vector<int>{0}, out), std::invalid_argument);
  Matrix<float> grad = Matrix<float>::Zero(4, 2);
  EXPECT_THROW(dist.add_entropy_grad(out, grad), std::invalid_argument);
}

}  // namespace
}  // namespace uavmarl::nn
