#include "core/nn/lstm.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/nn/gemm.h"
#include "core/nn/init.h"

namespace uavmarl::nn {
namespace {

void check_shape(const char* what, Index rows, Index cols, Index want_rows, Index want_cols) {
  if (rows != want_rows || cols != want_cols) {
    throw std::invalid_argument(std::string("lstm ") + what + " is " + shape_text(rows, cols) +
                                ", expected " + shape_text(want_rows, want_cols));
  }
}

// Pre-activation gates (4H x n) -> sigm(i), sigm(f), tanh(g), sigm(o), in place.
template <class S>
void activate_gates(MatrixMap<S> gates, Index hidden) {
  gates.topRows(2 * hidden).array() = gates.topRows(2 * hidden).array().logistic();
  gates.middleRows(2 * hidden, hidden).array() =
      gates.middleRows(2 * hidden, hidden).array().tanh();
  gates.bottomRows(hidden).array() = gates.bottomRows(hidden).array().logistic();
}

// c = f * c_prev + i * g. C may alias C_PREV (coefficient-wise).
template <class S, class CPrev, class C>
void update_cell(const MatrixMap<S>& gates, Index hidden, const CPrev& c_prev, C&& c) {
  c.array() = gates.middleRows(hidden, hidden).array() * c_prev.array() +
              gates.topRows(hidden).array() * gates.middleRows(2 * hidden, hidden).array();
}

}  // namespace

void sequence_mask(std::span<const int> seq_lens, Index num_steps, std::span<std::uint8_t> mask) {
  const auto sequences = static_cast<Index>(seq_lens.size());
  if (static_cast<Index>(mask.size()) != num_steps * sequences) {
    throw std::invalid_argument("sequence mask has " + std::to_string(mask.size()) +
                                " entries for " + std::to_string(num_steps) + " steps of " +
                                std::to_string(sequences) + " sequences");
  }
  for (Index t = 0; t < num_steps; ++t) {
    for (Index s = 0; s < sequences; ++s) mask[t * sequences + s] = t < seq_lens[s] ? 1 : 0;
  }
}

template <class S>
Lstm<S>::Lstm(ParameterSet<S>& params, std::string_view name, Index input_size, Index hidden_size,
              bool needs_input_grad, Precision precision)
    : w_ih_(&params.add(std::string(name) + "/weight_ih", 4 * hidden_size, input_size)),
      w_hh_(&params.add(std::string(name) + "/weight_hh", 4 * hidden_size, hidden_size)),
      b_(&params.add(std::string(name) + "/bias", 4 * hidden_size, 1)),
      needs_input_grad_(needs_input_grad),
      precision_(std::is_same_v<S, float> ? precision : Precision::kF32),
      gates_(4 * hidden_size),
      prev_h_(hidden_size),
      prev_c_(hidden_size),
      tanh_cells_(hidden_size),
      output_(hidden_size),
      final_h_(hidden_size),
      final_c_(hidden_size),
      gates_grad_(4 * hidden_size),
      input_grad_(needs_input_grad ? input_size : 0),
      carry_h_(hidden_size),
      carry_c_(hidden_size),
      work_h_(hidden_size),
      work_c_(hidden_size),
      step_gates_(4 * hidden_size) {}

template <class S>
void Lstm<S>::resize(Index num_steps, Index num_sequences) {
  steps_ = num_steps;
  sequences_ = num_sequences;
  const Index columns = num_steps * num_sequences;
  for (BatchMatrix<S>* buffer :
       {&gates_, &prev_h_, &prev_c_, &tanh_cells_, &output_, &gates_grad_, &input_grad_}) {
    buffer->resize(columns);
  }
  for (BatchMatrix<S>* buffer : {&final_h_, &final_c_, &carry_h_, &carry_c_, &work_h_, &work_c_}) {
    buffer->resize(num_sequences);
  }
}

template <class S>
ConstStridedMap<S> Lstm<S>::input() const {
  return ConstStridedMap<S>(input_data_, input_size(), steps_ * sequences_,
                            Eigen::OuterStride<>(input_stride_));
}

template <class S>
ConstMatrixMap<S> Lstm<S>::forward(const ConstMatrixRef<S>& input, const ConstMatrixRef<S>& h0,
                                   const ConstMatrixRef<S>& c0,
                                   std::span<const std::uint8_t> mask) {
  const Index hidden = hidden_size();
  const Index sequences = h0.cols();
  if (sequences <= 0 || input.cols() % sequences != 0) {
    throw std::invalid_argument("lstm input has " + std::to_string(input.cols()) +
                                " columns, not a multiple of " + std::to_string(sequences) +
                                " sequences");
  }
  const Index steps = input.cols() / sequences;
  check_shape("input", input.rows(), input.cols(), input_size(), steps * sequences);
  check_shape("initial h", h0.rows(), h0.cols(), hidden, sequences);
  check_shape("initial c", c0.rows(), c0.cols(), hidden, sequences);
  if (!mask.empty() && static_cast<Index>(mask.size()) != steps * sequences) {
    throw std::invalid_argument("lstm mask has " + std::to_string(mask.size()) +
                                " entries, expected " + std::to_string(steps * sequences));
  }
  resize(steps, sequences);
  mask_.assign(mask.begin(), mask.end());
  input_data_ = input.data();
  input_stride_ = input.outerStride();

  MatrixMap<S> gates = gates_.view();
  gates.colwise() = b_->value.col(0);
  add_input_product(input, gates);
  recurrent_bf16_ = bf16_batch(precision_, sequences);
  if constexpr (std::is_same_v<S, float>) {
    if (recurrent_bf16_) w_hh_bf16_.assign(w_hh_->value);  // for every step, both ways
  }
  prev_h_.columns(0, sequences) = h0;
  prev_c_.columns(0, sequences) = c0;
  for (Index t = 0; t < steps; ++t) forward_step(t);
  return output();
}

// GATES += W_ih INPUT over the whole chunk, in bf16 when the chunk is a bf16 batch.
template <class S>
void Lstm<S>::add_input_product(const ConstMatrixRef<S>& input, MatrixMap<S> gates) {
  bf16_pass_ = bf16_batch(precision_, input.cols());
  f32_products_ = f32_kernel(precision_, input.cols());
  if constexpr (std::is_same_v<S, float>) {
    if (bf16_pass_) {
      w_ih_bf16_.assign(w_ih_->value);  // kept, with the input, for backward's products
      input_bf16_.assign(input);
      add_product_bf16(w_ih_bf16_, Op::kPlain, input_bf16_, Op::kPlain, gates);
      return;
    }
  }
  add_product<S>(w_ih_->value, Op::kPlain, input, Op::kPlain, gates, f32_products_);
}

// OUT += op(W_hh) X for one step's B columns (forward: GATES += W_hh h_prev; backward:
// dh += W_hh^T dgates), in bf16 when B is a bf16 batch, as forward decided for the chunk.
template <class S>
void Lstm<S>::add_recurrent(Op op_w, const MatrixMap<S>& x, MatrixMap<S> out) {
  if constexpr (std::is_same_v<S, float>) {
    if (recurrent_bf16_) {
      step_bf16_.assign(x);
      add_product_bf16(w_hh_bf16_, op_w, step_bf16_, Op::kPlain, out);
      return;
    }
  }
  add_product<S>(w_hh_->value, op_w, x, Op::kPlain, out, f32_kernel(precision_, x.cols()));
}

template <class S>
void Lstm<S>::forward_step(Index t) {
  const Index hidden = hidden_size();
  const Index first = t * sequences_;
  MatrixMap<S> gates = gates_.columns(first, sequences_);
  const MatrixMap<S> h_prev = prev_h_.columns(first, sequences_);
  const MatrixMap<S> c_prev = prev_c_.columns(first, sequences_);
  const bool last = t + 1 == steps_;
  MatrixMap<S> h_next = last ? final_h_.view() : prev_h_.columns(first + sequences_, sequences_);
  MatrixMap<S> c_next = last ? final_c_.view() : prev_c_.columns(first + sequences_, sequences_);
  MatrixMap<S> tanh_c = tanh_cells_.columns(first, sequences_);
  MatrixMap<S> y = output_.columns(first, sequences_);

  add_recurrent(Op::kPlain, h_prev, gates);
  activate_gates<S>(gates, hidden);
  update_cell<S>(gates, hidden, c_prev, c_next);
  tanh_c.array() = c_next.array().tanh();
  y.array() = gates.bottomRows(hidden).array() * tanh_c.array();
  h_next = y;
  if (mask_.empty()) return;
  for (Index s = 0; s < sequences_; ++s) {
    if (is_real(t, s)) continue;
    h_next.col(s) = h_prev.col(s);
    c_next.col(s) = c_prev.col(s);
    y.col(s).setZero();
  }
}

template <class S>
void Lstm<S>::backward(const ConstMatrixRef<S>& output_grad) {
  check_shape("output gradient", output_grad.rows(), output_grad.cols(), hidden_size(),
              steps_ * sequences_);
  carry_h_.view().setZero();
  carry_c_.view().setZero();
  for (Index t = steps_; t-- > 0;) backward_step(t, output_grad);
  const MatrixMap<S> grad_gates = gates_grad_.view();
  b_->grad.noalias() += grad_gates.rowwise().sum();
  accumulate_chunk_grads(grad_gates);
}

// dW_ih, dW_hh and dx from the whole chunk's gate gradients.
template <class S>
void Lstm<S>::accumulate_chunk_grads(const MatrixMap<S>& grad_gates) {
  if constexpr (std::is_same_v<S, float>) {
    if (bf16_pass_) {
      gates_grad_bf16_.assign(grad_gates);
      prev_h_bf16_.assign(prev_h_.view());
      add_product_bf16(gates_grad_bf16_, Op::kPlain, input_bf16_, Op::kTransposed, w_ih_->grad);
      add_product_bf16(gates_grad_bf16_, Op::kPlain, prev_h_bf16_, Op::kTransposed, w_hh_->grad);
      if (needs_input_grad_) {
        set_product_bf16(w_ih_bf16_, Op::kTransposed, gates_grad_bf16_, Op::kPlain,
                         input_grad_.view());
      }
      return;
    }
  }
  add_product<S>(grad_gates, Op::kPlain, input(), Op::kTransposed, w_ih_->grad, f32_products_);
  add_product<S>(grad_gates, Op::kPlain, prev_h_.view(), Op::kTransposed, w_hh_->grad,
                 f32_products_);
  if (!needs_input_grad_) return;
  MatrixMap<S> grad_x = input_grad_.view();
  grad_x.setZero();
  add_product<S>(w_ih_->value, Op::kTransposed, grad_gates, Op::kPlain, grad_x, f32_products_);
}

// From dL/dh_t and dL/dc_t carried back from step t + 1 (plus this step's output
// gradient): the gate gradients of step t and the carries for step t - 1.
template <class S>
void Lstm<S>::backward_step(Index t, const ConstMatrixRef<S>& output_grad) {
  const Index hidden = hidden_size();
  const Index first = t * sequences_;
  const MatrixMap<S> gates = gates_.columns(first, sequences_);
  const auto i = gates.topRows(hidden).array();
  const auto f = gates.middleRows(hidden, hidden).array();
  const auto g = gates.middleRows(2 * hidden, hidden).array();
  const auto o = gates.bottomRows(hidden).array();
  const auto tanh_c = tanh_cells_.columns(first, sequences_).array();
  const auto c_prev = prev_c_.columns(first, sequences_).array();
  MatrixMap<S> grad_gates = gates_grad_.columns(first, sequences_);
  MatrixMap<S> dh = work_h_.view();
  MatrixMap<S> dc = work_c_.view();
  MatrixMap<S> carry_h = carry_h_.view();
  MatrixMap<S> carry_c = carry_c_.view();

  dh = output_grad.middleCols(first, sequences_) + carry_h;
  dc.array() = carry_c.array() + dh.array() * o * (S(1) - tanh_c.square());
  grad_gates.topRows(hidden).array() = dc.array() * g * i * (S(1) - i);
  grad_gates.middleRows(hidden, hidden).array() = dc.array() * c_prev * f * (S(1) - f);
  grad_gates.middleRows(2 * hidden, hidden).array() = dc.array() * i * (S(1) - g.square());
  grad_gates.bottomRows(hidden).array() = dh.array() * tanh_c * o * (S(1) - o);
  if (mask_.empty()) {
    carry_c.array() = dc.array() * f;
  } else {
    for (Index s = 0; s < sequences_; ++s) {
      if (is_real(t, s)) {
        carry_c.col(s).array() = dc.col(s).array() * f.col(s);
      } else {
        grad_gates.col(s).setZero();
      }
    }
  }
  dh.setZero();
  add_recurrent(Op::kTransposed, grad_gates, dh);
  if (!mask_.empty()) {
    for (Index s = 0; s < sequences_; ++s) {
      if (!is_real(t, s)) dh.col(s) = carry_h.col(s);
    }
  }
  carry_h = dh;
}

template <class S>
void Lstm<S>::step(const ConstMatrixRef<S>& input, const ConstMatrixRef<S>& h,
                   const ConstMatrixRef<S>& c, MatrixRef<S> h_out, MatrixRef<S> c_out) {
  const Index hidden = hidden_size();
  const Index agents = input.cols();
  check_shape("step input", input.rows(), input.cols(), input_size(), agents);
  check_shape("step h", h.rows(), h.cols(), hidden, agents);
  check_shape("step c", c.rows(), c.cols(), hidden, agents);
  check_shape("step h_out", h_out.rows(), h_out.cols(), hidden, agents);
  check_shape("step c_out", c_out.rows(), c_out.cols(), hidden, agents);
  step_gates_.resize(agents);
  MatrixMap<S> gates = step_gates_.view();
  gates.colwise() = b_->value.col(0);
  // Each call rounds W_ih and W_hh anew in bf16, as a Dense forward rounds its W.
  const Precision products =
      bf16_batch(precision_, agents) ? precision_ : f32_kernel(precision_, agents);
  add_product<S>(w_ih_->value, Op::kPlain, input, Op::kPlain, gates, products);
  add_product<S>(w_hh_->value, Op::kPlain, h, Op::kPlain, gates, products);
  activate_gates<S>(gates, hidden);
  update_cell<S>(gates, hidden, c, c_out);
  h_out.array() = gates.bottomRows(hidden).array() * c_out.array().tanh();
}

template <class S>
void Lstm<S>::init_pytorch_default(Rng& rng) {
  const S bound = static_cast<S>(1.0 / std::sqrt(static_cast<double>(hidden_size())));
  uniform_init<S>(rng, bound, w_ih_->value);
  uniform_init<S>(rng, bound, w_hh_->value);
  uniform_init<S>(rng, bound, b_->value);
  Matrix<S> second(b_->value.rows(), 1);
  uniform_init<S>(rng, bound, second);
  b_->value += second;
}

template class Lstm<float>;
template class Lstm<double>;

}  // namespace uavmarl::nn
