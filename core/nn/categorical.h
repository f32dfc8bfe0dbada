// The categorical action distribution over K logits per column (RLlib's TorchCategorical
// over the 5 UAV actions): log-softmax computed stably (max subtracted), then
//   log p(a) = z_a - logsumexp(z)          H = -sum_k p_k log p_k
//   KL(p_old || p_new) = sum_k p_old,k (log p_old,k - log p_new,k)
// and their gradients with respect to the logits z of THIS distribution:
//   d log p(a) / dz_k = [k = a] - p_k
//   dH / dz_k         = -p_k (log p_k + H)
//   dKL / dz_new,k    = p_new,k - p_old,k       (p_old held constant)
// The add_*_grad functions add COEFF(column) times these into a K x batch gradient, so a
// loss that is a weighted sum over samples (PPO's surrogate, the entropy bonus, the KL
// penalty) builds dL/dlogits in one buffer before the network's backward().
// Sampling is inverse-CDF with one uniform draw per column from the caller's Rng, so a
// seeded run picks the same actions.
#pragma once

#include <span>

#include "core/nn/tensor.h"
#include "core/random/rng.h"

namespace uavmarl::nn {

template <class S>
class Categorical {
 public:
  Categorical() = default;

  // LOGITS: K x batch. Computes and keeps log-probabilities and probabilities.
  void set_logits(const ConstMatrixRef<S>& logits);

  Index num_actions() const { return log_probs_.rows(); }
  Index batch() const { return log_probs_.cols(); }
  ConstMatrixMap<S> log_probs() const { return log_probs_.view(); }
  ConstMatrixMap<S> probs() const { return probs_.view(); }

  // One draw per column, in column order: ACTIONS[b] ~ p(. | column b).
  void sample(Rng& rng, std::span<int> actions) const;
  // The action whose cumulative probability first exceeds U in [0, 1), for column B.
  int sample_column(Index column, double u) const;
  // The most likely action (the lowest index among ties), for deterministic evaluation.
  void argmax(std::span<int> actions) const;

  void log_prob(std::span<const int> actions, VectorRef<S> out) const;
  void entropy(VectorRef<S> out) const;
  // KL(OLD || this) per column; OLD has the same shape.
  void kl_from(const Categorical& old, VectorRef<S> out) const;

  // GRAD (K x batch) += COEFF[b] * d/dlogits of the quantity in column b.
  void add_log_prob_grad(std::span<const int> actions, const ConstVectorRef<S>& coeff,
                         MatrixRef<S> grad) const;
  void add_entropy_grad(const ConstVectorRef<S>& coeff, MatrixRef<S> grad) const;
  void add_kl_grad(const Categorical& old, const ConstVectorRef<S>& coeff, MatrixRef<S> grad) const;

 private:
  void check_actions(std::size_t count) const;
  void check_action(int action) const;
  void check_grad(const MatrixRef<S>& grad) const;
  void check_batch(Index count, const char* what) const;
  S column_entropy(Index column) const;

  BatchMatrix<S> log_probs_;
  BatchMatrix<S> probs_;
};

extern template class Categorical<float>;
extern template class Categorical<double>;

}  // namespace uavmarl::nn
