// ppo-lstm (algorithms/README.md, "PPO", variant `ppo-lstm`): PPO as ppo.h runs it (GAE with
// bootstrapping on truncation only, advantages standardised per batch, num_epochs passes,
// KL coefficient adapted after each iteration) over a recurrent policy
// (lstm_actor_critic.h). What the recurrence changes:
//   * Sampling is the shared rollout (rollout.h) with this class as its RolloutModel: it
//     keeps a state (h, c) per agent (environment x UAV), zero at each of its episode
//     starts, and advances it one step per action. The state every chunk starts from is
//     stored beside the rollout (sequence_chunks.h).
//   * A value for bootstrapping (a truncated episode's final observation, the fragment's
//     last observation) is the critic's on that observation with the state advanced
//     through it from the agent's current state, without changing that state (RLlib's
//     get_single_step_input_dict(index="last")).
//   * Training runs on whole chunks: minibatch_size / max_seq_len chunks per minibatch
//     (RLlib: 128 timesteps -> 128 / 20 = 6 sequences; at least 1), the chunks reshuffled
//     each epoch and floor(chunks / per-minibatch) minibatches per epoch (leftover
//     chunks sit out that epoch, as ppo's leftover samples do). RLlib does not shuffle
//     recurrent data at all and slices the padded batch at 128 timesteps, giving 6 or 7
//     sequences per slice; whole chunks and a shuffle per epoch are the spec's "reshuffled
//     each epoch" in a form that keeps every chunk intact.
//   * Losses are means over a minibatch's real steps (recurrent_ppo_loss.h).
// Every buffer is sized in the constructor, the chunks' initial states for the worst
// case of one chunk per sample: 2 x cell_size floats per sample (65 MB at the defaults,
// 32,000 samples of 256 cells), what RLlib holds too, as it keeps every step's state_out
// until it chops the batch into sequences.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "algorithms/common/rollout.h"
#include "algorithms/common/rollout_model.h"
#include "algorithms/common/value_normalizer.h"
#include "algorithms/ppo_lstm/lstm_actor_critic.h"
#include "algorithms/ppo_lstm/ppo_lstm_config.h"
#include "algorithms/ppo_lstm/recurrent_ppo_loss.h"
#include "algorithms/ppo_lstm/sequence_chunks.h"
#include "core/algorithm.h"
#include "core/env/vec_env.h"
#include "core/nn/adam.h"
#include "core/train/train_keys.h"

namespace uavmarl {

class PpoLstm final : public Algorithm, private RolloutModel {
 public:
  explicit PpoLstm(const TrainContext& context);

  UAVMARL_ALGORITHM_OVERRIDES;

  // The first half of an iteration, sampling and advantages, apart for tests.
  void collect(IterationStats& stats);
  // The sampler's recurrent states alone (group/h and group/c, [agents, cell_size]):
  // part of save_sampler()/load_sampler(); load throws UsageError on another shape.
  void save_recurrent_state(h5::Location group) const;
  void load_recurrent_state(h5::Location group);

  // What tests inspect.
  int fragment_length() const { return fragment_; }
  int chunks_per_minibatch() const { return chunks_per_minibatch_; }
  std::span<const SequenceChunk> chunks() const { return chunker_.chunks(); }
  // Chunk k's stored initial state: cell_size values each.
  std::span<const float> chunk_h0(int k) const;
  std::span<const float> chunk_c0(int k) const;
  // Agent-major rollout: sample (agent a, step t) at a * fragment + t.
  std::span<const float> rollout_observations() const {
    return {rollout_.observations().data(), static_cast<size_t>(rollout_.observations().size())};
  }
  std::span<const float> rollout_logits() const {
    return {rollout_.logits().data(), static_cast<size_t>(rollout_.logits().size())};
  }
  std::span<const uint8_t> rollout_episode_end() const { return rollout_.episode_end(); }
  const LstmActorCritic<float>& network() const { return net_; }
  const nn::Matrix<float>& sampler_h() const { return h_; }
  const nn::Matrix<float>& sampler_c() const { return c_; }

 private:
  void sample(IterationStats& stats);
  // RolloutModel: the recurrent step, bootstrapping from probe states, and the reset.
  PolicyValue step(const nn::ConstMatrixRef<float>& obs) override;
  nn::ConstMatrixMap<float> bootstrap_values(const nn::ConstMatrixRef<float>& obs,
                                             int first_agent) override;
  void end_episode(int agent) override;
  void compute_advantages();
  void learn(IterationStats& stats);
  void learn_minibatch(std::span<const int> picked, RecurrentLossTerms& sums);

  PpoLstmConfig config_;
  TrainSettings train_;
  Rng rng_;  // action sampling and chunk shuffles, in a fixed order
  LstmActorCritic<float> net_;
  nn::Adam<float> adam_;
  VecEnv envs_;
  double kl_coeff_;
  int fragment_ = 0;  // steps per environment per iteration
  int agents_ = 0;    // environments x fleet
  int obs_size_ = 0;
  int cell_ = 0;
  int chunks_per_minibatch_ = 0;
  int64_t samples_ = 0;  // agents x fragment

  // ppo_lstm.vf_normalize: the value targets' running moments, and this batch's targets
  // normalised by them (what the critic regresses on).
  std::optional<ValueNormalizer> value_norm_;
  std::vector<float> normalized_targets_;

  Rollout rollout_;  // agent-major
  SequenceChunker chunker_;
  nn::Matrix<float> chunk_h0_, chunk_c0_;  // cell x (most chunks): column k is chunk k's start
  // Sampler state: column a is agent a's (h, c).
  nn::Matrix<float> h_, c_;
  nn::Matrix<float> probe_h_, probe_c_;  // bootstrapping steps that leave h_, c_ alone
  // Learning. A minibatch's chunks are split into ppo_lstm.minibatch_shards contiguous
  // parts (at most one per chunk), whose gradients are computed in parallel, each with its
  // own batch and loss scratch on its own network (part 0 on net_, the others on replicas
  // holding net_'s values), and summed in part order: logical, like workers, so the bits
  // depend on the number of parts, never on --threads.
  struct MinibatchPart {
    std::unique_ptr<LstmActorCritic<float>> replica;  // null for part 0
    ChunkBatch<float> batch;
    RecurrentPpoLoss<float> loss;
    RecurrentLossTerms terms;
  };
  LstmActorCritic<float>& part_net(size_t p) { return p == 0 ? net_ : *parts_[p]->replica; }
  void gather_chunks(std::span<const int> picked, ChunkBatch<float>& batch) const;
  std::vector<int> order_;  // chunk indices, reshuffled each epoch
  std::vector<std::unique_ptr<MinibatchPart>> parts_;
};

void register_ppo_lstm(class Registry& registry);

}  // namespace uavmarl
