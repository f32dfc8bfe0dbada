#include "core/nn/categorical.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace uavmarl::nn {

template <class S>
void Categorical<S>::set_logits(const ConstMatrixRef<S>& logits) {
  if (logits.rows() <= 0) throw std::invalid_argument("categorical needs at least one logit");
  if (log_probs_.rows() != logits.rows()) {
    log_probs_ = BatchMatrix<S>(logits.rows());
    probs_ = BatchMatrix<S>(logits.rows());
  }
  log_probs_.resize(logits.cols());
  probs_.resize(logits.cols());
  MatrixMap<S> log_p = log_probs_.view();
  MatrixMap<S> p = probs_.view();
  for (Index b = 0; b < logits.cols(); ++b) {
    const S shift = logits.col(b).maxCoeff();
    const S log_sum = std::log((logits.col(b).array() - shift).exp().sum());
    log_p.col(b).array() = logits.col(b).array() - (shift + log_sum);
  }
  p.array() = log_p.array().exp();
}

template <class S>
void Categorical<S>::check_actions(std::size_t count) const {
  check_batch(static_cast<Index>(count), "actions");
}

template <class S>
void Categorical<S>::check_action(int action) const {
  if (action < 0 || action >= num_actions()) {
    throw std::invalid_argument("action " + std::to_string(action) + " outside [0, " +
                                std::to_string(num_actions()) + ")");
  }
}

template <class S>
void Categorical<S>::check_grad(const MatrixRef<S>& grad) const {
  if (grad.rows() != num_actions() || grad.cols() != batch()) {
    throw std::invalid_argument("categorical gradient is " + shape_text(grad.rows(), grad.cols()) +
                                ", expected " + shape_text(num_actions(), batch()));
  }
}

template <class S>
void Categorical<S>::check_batch(Index count, const char* what) const {
  if (count != batch()) {
    throw std::invalid_argument(std::string("categorical ") + what + " has " +
                                std::to_string(count) + " entries for a batch of " +
                                std::to_string(batch()));
  }
}

template <class S>
int Categorical<S>::sample_column(Index column, double u) const {
  const ConstMatrixMap<S> p = probs();
  double total = 0.0;
  for (Index k = 0; k < p.rows(); ++k) total += static_cast<double>(p(k, column));
  const double target = u * total;
  double cumulative = 0.0;
  int last_possible = 0;
  for (Index k = 0; k < p.rows(); ++k) {
    const double pk = static_cast<double>(p(k, column));
    if (pk <= 0.0) continue;
    cumulative += pk;
    last_possible = static_cast<int>(k);
    if (target < cumulative) return last_possible;
  }
  return last_possible;  // rounding left TARGET at the very top
}

template <class S>
void Categorical<S>::sample(Rng& rng, std::span<int> actions) const {
  check_actions(actions.size());
  for (Index b = 0; b < batch(); ++b) actions[b] = sample_column(b, rng.uniform());
}

template <class S>
void Categorical<S>::argmax(std::span<int> actions) const {
  check_actions(actions.size());
  const ConstMatrixMap<S> log_p = log_probs();
  for (Index b = 0; b < batch(); ++b) {
    Index best = 0;
    log_p.col(b).maxCoeff(&best);
    actions[b] = static_cast<int>(best);
  }
}

template <class S>
void Categorical<S>::log_prob(std::span<const int> actions, VectorRef<S> out) const {
  check_actions(actions.size());
  check_batch(out.size(), "log_prob output");
  const ConstMatrixMap<S> log_p = log_probs();
  for (Index b = 0; b < batch(); ++b) {
    check_action(actions[b]);
    out(b) = log_p(actions[b], b);
  }
}

template <class S>
S Categorical<S>::column_entropy(Index column) const {
  // p log p -> 0 as p -> 0; log_p is finite for any finite logits.
  return -(probs_.view().col(column).array() * log_probs_.view().col(column).array()).sum();
}

template <class S>
void Categorical<S>::entropy(VectorRef<S> out) const {
  check_batch(out.size(), "entropy output");
  for (Index b = 0; b < batch(); ++b) out(b) = column_entropy(b);
}

template <class S>
void Categorical<S>::kl_from(const Categorical& old, VectorRef<S> out) const {
  check_batch(old.batch(), "old distribution");
  check_batch(out.size(), "kl output");
  const ConstMatrixMap<S> old_p = old.probs();
  const ConstMatrixMap<S> old_log_p = old.log_probs();
  const ConstMatrixMap<S> log_p = log_probs();
  for (Index b = 0; b < batch(); ++b) {
    out(b) = (old_p.col(b).array() * (old_log_p.col(b).array() - log_p.col(b).array())).sum();
  }
}

template <class S>
void Categorical<S>::add_log_prob_grad(std::span<const int> actions, const ConstVectorRef<S>& coeff,
                                       MatrixRef<S> grad) const {
  check_actions(actions.size());
  check_batch(coeff.size(), "log_prob coefficients");
  check_grad(grad);
  const ConstMatrixMap<S> p = probs();
  for (Index b = 0; b < batch(); ++b) {
    check_action(actions[b]);
    grad.col(b) -= coeff(b) * p.col(b);
    grad(actions[b], b) += coeff(b);
  }
}

template <class S>
void Categorical<S>::add_entropy_grad(const ConstVectorRef<S>& coeff, MatrixRef<S> grad) const {
  check_batch(coeff.size(), "entropy coefficients");
  check_grad(grad);
  const ConstMatrixMap<S> p = probs();
  const ConstMatrixMap<S> log_p = log_probs();
  for (Index b = 0; b < batch(); ++b) {
    const S h = column_entropy(b);
    grad.col(b).array() -= coeff(b) * p.col(b).array() * (log_p.col(b).array() + h);
  }
}

template <class S>
void Categorical<S>::add_kl_grad(const Categorical& old, const ConstVectorRef<S>& coeff,
                                 MatrixRef<S> grad) const {
  check_batch(old.batch(), "old distribution");
  check_batch(coeff.size(), "kl coefficients");
  check_grad(grad);
  const ConstMatrixMap<S> p = probs();
  const ConstMatrixMap<S> old_p = old.probs();
  for (Index b = 0; b < batch(); ++b) grad.col(b) += coeff(b) * (p.col(b) - old_p.col(b));
}

template class Categorical<float>;
template class Categorical<double>;

}  // namespace uavmarl::nn
