// One LSTM layer, as torch nn.LSTM (which RLlib's `use_lstm` wrapper runs), gate rows in
// torch's order i, f, g, o:
//   [i f g o] = [sigm sigm tanh sigm](W_ih x_t + W_hh h_{t-1} + b)
//   c_t = f * c_{t-1} + i * g            h_t = o * tanh(c_t)
// W_ih is 4H x I, W_hh is 4H x H, and b is torch's bias_ih + bias_hh in one vector (the
// two only ever appear summed).
//
// Training runs B sequences of T steps at once (RLlib's max_seq_len chunks), TIME-MAJOR:
// column t * B + s of the input and of the output is step t of sequence s, so the dense
// trunk before the LSTM and the heads after it see one plain batch of T * B columns. Each
// sequence starts from its own initial state (the state sampling had at its first step).
// A mask of T * B bytes marks real steps (1) and padded ones (0). A padded step leaves the
// state as it was, so later real steps see the state of the last real step before it; its
// output is zero and it gets and passes no gradient (its output gradient is ignored).
// backward() is truncated BPTT within the chunk: no gradient enters from beyond step T.
// step() is the single-step forward for acting, on states the caller keeps per agent.
//
// In Precision::kBf16 (precision.h; float layers only) every product follows a Dense
// layer's rule (dense.h, gemm.h): bf16 inputs with fp32 accumulation for a batch of more
// than kFp32MaxBatch columns, fp32 for smaller ones. So in training the products over the
// whole chunk (T x B columns: W_ih x forward; dW_ih, dW_hh and dx backward) run in bf16,
// with W_ih and the input rounded once in forward and the gate gradient once for the three;
// the recurrent products of each step (W_hh h_{t-1} forward, W_hh^T dgates_t backward) have
// B columns, one per sequence, and run in bf16 only for more than 16 sequences (W_hh
// rounded once per chunk): at ppo-lstm's defaults a minibatch part has 12-13, so they stay
// fp32. step() takes bf16 when it steps more than 16 agents (sampling; acting for one fleet
// is fp32). The gates' activations, the cell state and h are fp32 throughout.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "core/nn/gemm.h"
#include "core/nn/parameter_set.h"
#include "core/nn/precision.h"
#include "core/nn/tensor.h"
#include "core/random/rng.h"

namespace uavmarl::nn {

// RLlib's padding: sequence s is real for its first SEQ_LENS[s] steps, then padded.
// MASK receives NUM_STEPS * seq_lens.size() entries, time-major.
void sequence_mask(std::span<const int> seq_lens, Index num_steps, std::span<std::uint8_t> mask);

template <class S>
class Lstm {
 public:
  // Registers NAME/weight_ih (4H x I), NAME/weight_hh (4H x H) and NAME/bias (4H x 1).
  // PRECISION of the chunk-wide products (see above; f32 for double layers).
  Lstm(ParameterSet<S>& params, std::string_view name, Index input_size, Index hidden_size,
       bool needs_input_grad, Precision precision = Precision::kF32);
  Lstm(Lstm&&) noexcept = default;
  Lstm& operator=(Lstm&&) noexcept = default;

  // Another layer over the same parameters with buffers of its own (see Dense).
  Lstm share_parameters() const { return Lstm(*this); }

  Index input_size() const { return w_ih_->value.cols(); }
  Index hidden_size() const { return w_hh_->value.cols(); }
  Index num_steps() const { return steps_; }
  Index num_sequences() const { return sequences_; }
  Precision precision() const { return precision_; }

  void resize(Index num_steps, Index num_sequences);

  // INPUT: I x (T * B), time-major, alive and unchanged until backward(); H0, C0: H x B.
  // MASK: T * B entries, or empty when every step is real. T is input.cols() / B.
  ConstMatrixMap<S> forward(const ConstMatrixRef<S>& input, const ConstMatrixRef<S>& h0,
                            const ConstMatrixRef<S>& c0, std::span<const std::uint8_t> mask = {});
  // OUTPUT_GRAD: dL/d(output), H x (T * B). Adds into the parameter gradients and fills
  // input_grad() (if needs_input_grad), initial_h_grad() and initial_c_grad().
  void backward(const ConstMatrixRef<S>& output_grad);

  // h_t at real steps, 0 at padded ones: H x (T * B).
  ConstMatrixMap<S> output() const { return output_.view(); }
  // Each sequence's state after its last real step: H x B.
  ConstMatrixMap<S> final_h() const { return final_h_.view(); }
  ConstMatrixMap<S> final_c() const { return final_c_.view(); }
  ConstMatrixMap<S> input_grad() const { return input_grad_.view(); }
  ConstMatrixMap<S> initial_h_grad() const { return carry_h_.view(); }
  ConstMatrixMap<S> initial_c_grad() const { return carry_c_.view(); }

  // One step for B agents: INPUT I x B, states H x B. H_OUT and C_OUT may be H and C.
  void step(const ConstMatrixRef<S>& input, const ConstMatrixRef<S>& h, const ConstMatrixRef<S>& c,
            MatrixRef<S> h_out, MatrixRef<S> c_out);

  // torch nn.LSTM's default: every weight U(-k, k), k = 1 / sqrt(H); the bias is the sum
  // of two such draws (bias_ih + bias_hh).
  void init_pytorch_default(Rng& rng);

  Parameter<S>& input_weight() { return *w_ih_; }
  Parameter<S>& recurrent_weight() { return *w_hh_; }
  Parameter<S>& bias() { return *b_; }

 private:
  Lstm(const Lstm&) = default;
  ConstStridedMap<S> input() const;
  bool is_real(Index step, Index sequence) const {
    return mask_.empty() || mask_[step * sequences_ + sequence] != 0;
  }
  void add_input_product(const ConstMatrixRef<S>& input, MatrixMap<S> gates);
  void add_recurrent(Op op_w, const MatrixMap<S>& x, MatrixMap<S> out);
  void forward_step(Index t);
  void backward_step(Index t, const ConstMatrixRef<S>& output_grad);
  void accumulate_chunk_grads(const MatrixMap<S>& grad_gates);

  Parameter<S>* w_ih_;
  Parameter<S>* w_hh_;
  Parameter<S>* b_;
  bool needs_input_grad_;
  Precision precision_;
  bool bf16_pass_ = false;  // the last forward() ran its chunk-wide product in bf16
  Precision f32_products_ = Precision::kF32;  // its fp32 kernel otherwise (gemm.h f32_kernel)
  bool recurrent_bf16_ = false;               // ... and its per-step recurrent products
  Bf16Matrix w_ih_bf16_, input_bf16_, gates_grad_bf16_, prev_h_bf16_;
  Bf16Matrix w_hh_bf16_, step_bf16_;  // step_bf16_: one step's h_{t-1}, or its dgates
  Index steps_ = 0;
  Index sequences_ = 0;
  const S* input_data_ = nullptr;
  Index input_stride_ = 0;
  std::vector<std::uint8_t> mask_;  // empty: every step real
  // Forward, per column of the chunk.
  BatchMatrix<S> gates_;       // 4H: activated i, f, g, o
  BatchMatrix<S> prev_h_;      // H: the state each step starts from
  BatchMatrix<S> prev_c_;      // H
  BatchMatrix<S> tanh_cells_;  // H: tanh(c_t)
  BatchMatrix<S> output_;      // H
  BatchMatrix<S> final_h_;     // H x B
  BatchMatrix<S> final_c_;     // H x B
  // Backward.
  BatchMatrix<S> gates_grad_;  // 4H: dL/d(pre-activation gates)
  BatchMatrix<S> input_grad_;  // I
  BatchMatrix<S> carry_h_;     // H x B: dL/dh_{t-1}, at the end dL/dh0
  BatchMatrix<S> carry_c_;     // H x B
  BatchMatrix<S> work_h_;      // H x B
  BatchMatrix<S> work_c_;      // H x B
  // step().
  BatchMatrix<S> step_gates_;  // 4H x B
};

extern template class Lstm<float>;
extern template class Lstm<double>;

}  // namespace uavmarl::nn
