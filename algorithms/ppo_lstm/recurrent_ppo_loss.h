// PPO's loss on a minibatch of recurrent chunks (algorithms/README.md, "PPO" and `ppo-lstm`):
// the same per-step terms as ppo (ppo_loss.h: clipped surrogate, clamped squared value
// error) plus the KL(old || new) penalty and the entropy bonus,
//   L = mean(surrogate) + vf_coeff mean(value error) - ent_coeff mean(H) + kl_coeff mean(KL)
// where every mean runs over the REAL steps of the minibatch only (RLlib's
// reduce_mean_valid over sequence_mask(seq_lens, max_seq_len)); padded steps add nothing
// and get no gradient. Forward: trunk over all T x B columns, the LSTM from each chunk's
// stored initial state with the mask, both heads on its output. Backward: truncated BPTT
// within the chunk (nn::Lstm), the two heads' input gradients summed into the LSTM's.
// Templated so that a test can check the whole loss by finite differences in double.
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/ppo_lstm/lstm_actor_critic.h"
#include "core/nn/categorical.h"
#include "core/nn/tensor.h"

namespace uavmarl {

// B chunks padded to T steps, time-major: column t * B + s is step t of chunk s.
template <class S>
struct ChunkBatch {
  void resize(int observation_size, int cell_size, int steps, int sequences);
  int steps = 0;
  int sequences = 0;
  nn::Matrix<S> obs;          // observation_size x T*B, zero at padded steps
  nn::Matrix<S> h0, c0;       // cell_size x B: the state sampling had at each chunk's start
  std::vector<uint8_t> mask;  // T*B: 1 at real steps
  std::vector<int> actions;   // T*B (0 at padded steps)
  nn::Matrix<S> old_logits;   // 5 x T*B: the sampling policy's logits
  std::vector<S> old_logp;    // T*B: log pi_old(action)
  std::vector<S> advantages;  // T*B: standardised
  std::vector<S> value_targets;
};

struct RecurrentLossSettings {
  double clip_param = 0.3;
  double vf_clip_param = 10.0;
  double vf_loss_coeff = 1.0;
  double entropy_coeff = 0.0;
  double kl_coeff = 0.2;
};

struct RecurrentLossTerms {
  double total = 0;        // L above
  double policy_loss = 0;  // mean surrogate
  double value_loss = 0;   // mean clamped squared error, before vf_coeff
  double entropy = 0;
  double kl = 0;
  int real_steps = 0;
};

template <class S>
class RecurrentPpoLoss {
 public:
  // Forward and backward on BATCH: ADDS dL/dparameters into NET's gradients (zero them
  // first). Throws std::invalid_argument for a batch without a real step. The means run
  // over MEAN_OVER_STEPS steps when given (> 0; a part of a minibatch split in shards,
  // whose parts' terms and gradients then sum to the whole's), else over BATCH's own real
  // steps.
  RecurrentLossTerms compute(LstmActorCritic<S>& net, const ChunkBatch<S>& batch,
                             const RecurrentLossSettings& settings, int mean_over_steps = 0);

 private:
  nn::Categorical<S> new_dist_, old_dist_;
  nn::Vector<S> logp_, kl_, entropy_, coeff_;
  nn::Matrix<S> logits_grad_, value_grad_, features_grad_;
};

extern template struct ChunkBatch<float>;
extern template struct ChunkBatch<double>;
extern template class RecurrentPpoLoss<float>;
extern template class RecurrentPpoLoss<double>;

}  // namespace uavmarl
