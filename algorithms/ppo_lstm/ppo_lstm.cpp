#include "algorithms/ppo_lstm/ppo_lstm.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tbb/parallel_for.h>

#include "algorithms/common/learner_checkpoint.h"
#include "algorithms/common/minibatch_parts.h"
#include "algorithms/common/normalizer_io.h"
#include "algorithms/ppo/ppo_loss.h"
#include "algorithms/ppo_lstm/lstm_policy.h"
#include "core/checkpoint/vec_env_state.h"
#include "core/error.h"
#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/group.h"
#include "core/nn/grad_clip.h"
#include "core/nn/precision.h"
#include "core/registry.h"
#include "core/train/shaping_gamma.h"

namespace uavmarl {
namespace {

constexpr uint64_t kInitStream = 1, kSampleStream = 2, kEnvStream = 3;

void write_state(h5::Location group, const char* name, const nn::Matrix<float>& state) {
  // Column a is agent a's state: row-major [agents, cell] is the same memory.
  h5::write_array<float>(group, name, state.data(),
                         {static_cast<hsize_t>(state.cols()), static_cast<hsize_t>(state.rows())});
}

h5::Array<float> read_state(h5::Location group, const char* name, const nn::Matrix<float>& like) {
  auto array = h5::read_array<float>(group, name);
  const std::vector<hsize_t> want = {static_cast<hsize_t>(like.cols()),
                                     static_cast<hsize_t>(like.rows())};
  if (array.dims != want) {
    std::string found;
    for (hsize_t d : array.dims) found += (found.empty() ? "" : ", ") + std::to_string(d);
    throw UsageError(std::string("sampler state ") + name + " is [" + found +
                     "]; this configuration needs [" + std::to_string(want[0]) + ", " +
                     std::to_string(want[1]) + "] (agents = environments x fleet, " +
                     "ppo_lstm.cell_size)");
  }
  return array;
}

}  // namespace

PpoLstm::PpoLstm(const TrainContext& context)
    : config_(ppo_lstm_config_from(context.config)),
      train_(train_settings_from(context.config)),
      rng_(derive_seed(context.seed, kSampleStream)),
      net_(Env::observation_size(context.env), config_.ppo.hidden, config_.cell_size,
           derive_seed(context.seed, kInitStream), nn::precision_from(context.config)),
      adam_(net_.params),
      envs_(context.env, context.scenario, train_.envs(), derive_seed(context.seed, kEnvStream)),
      kl_coeff_(config_.ppo.kl_coeff),
      rollout_(0, 0, 0),
      chunker_(0, 0, 1) {
  const PpoConfig& ppo = config_.ppo;
  check_shaping_gamma(context.env, ppo.gamma, "ppo_lstm.gamma");
  fragment_ = ppo_fragment_length(ppo, train_, context.env.fleet_size);
  agents_ = envs_.agents();
  obs_size_ = envs_.observation_size();
  cell_ = config_.cell_size;
  samples_ = static_cast<int64_t>(agents_) * fragment_;
  if (samples_ < ppo.minibatch_size) {
    throw UsageError("ppo_lstm.minibatch_size = " + std::to_string(ppo.minibatch_size) +
                     " is larger than an iteration's " + std::to_string(samples_) +
                     " samples (ppo_lstm.train_batch_size, train.workers x train.envs_per_worker, "
                     "fleet.size); allowed: at most " +
                     std::to_string(samples_));
  }
  // At least agents x ceil(fragment / max_seq_len) >= minibatch / max_seq_len chunks.
  chunks_per_minibatch_ = std::max(1, ppo.minibatch_size / config_.max_seq_len);
  const auto n = static_cast<size_t>(samples_);
  rollout_ = Rollout(agents_, fragment_, obs_size_);
  chunker_ = SequenceChunker(agents_, fragment_, config_.max_seq_len);
  chunk_h0_.setZero(cell_, chunker_.capacity());
  chunk_c0_.setZero(cell_, chunker_.capacity());
  h_.setZero(cell_, agents_);
  c_.setZero(cell_, agents_);
  probe_h_.setZero(cell_, agents_);
  probe_c_.setZero(cell_, agents_);
  order_.resize(n);
  const int shards = std::clamp(ppo.minibatch_shards, 1, chunks_per_minibatch_);
  for (int p = 0; p < shards; ++p) {
    auto part = std::make_unique<MinibatchPart>();
    const auto slice = minibatch_part_size(chunks_per_minibatch_, shards, p);
    part->batch.resize(obs_size_, cell_, config_.max_seq_len, static_cast<int>(slice));
    if (p > 0) {
      part->replica = std::make_unique<LstmActorCritic<float>>(
          obs_size_, ppo.hidden, cell_, derive_seed(context.seed, kInitStream),
          nn::precision_from(context.config));
      part->replica->params.copy_values_from(net_.params);
    }
    parts_.push_back(std::move(part));
  }
  if (config_.vf_normalize) {
    value_norm_.emplace();
    normalized_targets_.resize(n);
  }
  envs_.reset();
}

std::vector<std::string> PpoLstm::scalar_names() const {
  return {"policy_loss", "value_loss", "entropy", "kl", "learning_rate", "kl_coeff"};
}

IterationStats PpoLstm::train_iteration() {
  IterationStats stats;
  collect(stats);
  learn(stats);
  return stats;
}

void PpoLstm::collect(IterationStats& stats) {
  sample(stats);
  compute_advantages();
}

std::span<const float> PpoLstm::chunk_h0(int k) const {
  return {chunk_h0_.col(k).data(), static_cast<size_t>(cell_)};
}
std::span<const float> PpoLstm::chunk_c0(int k) const {
  return {chunk_c0_.col(k).data(), static_cast<size_t>(cell_)};
}

void PpoLstm::sample(IterationStats& stats) {
  chunker_.begin_rollout();
  rollout_.collect(envs_, *this, rng_, stats, value_norm_ ? &*value_norm_ : nullptr);
}

// Every agent's step: the chunks that start here keep the state they start from, then
// the states advance through OBS.
PolicyValue PpoLstm::step(const nn::ConstMatrixRef<float>& obs) {
  for (int a = 0; a < agents_; ++a) {
    const int chunk = chunker_.add_step(a);
    if (chunk < 0) continue;
    chunk_h0_.col(chunk) = h_.col(a);
    chunk_c0_.col(chunk) = c_.col(a);
  }
  net_.lstm.step(net_.trunk.forward(obs), h_, c_, h_, c_);
  const auto logits = net_.logits.forward(h_);
  return {logits, net_.value.forward(h_)};
}

// The critic's value of OBS with each agent's state advanced through it into the probe
// states; h_ and c_ stay as they are.
nn::ConstMatrixMap<float> PpoLstm::bootstrap_values(const nn::ConstMatrixRef<float>& obs,
                                                    int first_agent) {
  const auto count = obs.cols();
  net_.lstm.step(net_.trunk.forward(obs), h_.middleCols(first_agent, count),
                 c_.middleCols(first_agent, count), probe_h_.leftCols(count),
                 probe_c_.leftCols(count));
  return net_.value.forward(probe_h_.leftCols(count));
}

// Each UAV starts its next episode from a zero state, in a new chunk.
void PpoLstm::end_episode(int agent) {
  chunker_.end_episode(agent);
  h_.col(agent).setZero();
  c_.col(agent).setZero();
}

void PpoLstm::compute_advantages() {
  rollout_.compute_gae(config_.ppo.gamma, config_.ppo.lambda);
  rollout_.standardize_advantages();
  if (value_norm_) {  // this batch's targets join the moments before the critic learns them
    value_norm_->update(rollout_.value_targets());
    value_norm_->normalize(rollout_.value_targets(), normalized_targets_);
  }
}

void PpoLstm::learn(IterationStats& stats) {
  const auto chunks = static_cast<int>(chunker_.chunks().size());
  const int per_minibatch = chunks_per_minibatch_;
  const int minibatches = chunks / per_minibatch;
  RecurrentLossTerms sums;
  for (int k = 0; k < chunks; ++k) order_[k] = k;
  for (int epoch = 0; epoch < config_.ppo.num_epochs; ++epoch) {
    for (int k = chunks - 1; k > 0; --k) {  // reshuffle each epoch
      std::swap(order_[k], order_[rng_.below(static_cast<uint32_t>(k + 1))]);
    }
    for (int b = 0; b < minibatches; ++b) {
      learn_minibatch(
          std::span(order_).subspan(static_cast<size_t>(b) * per_minibatch, per_minibatch), sums);
    }
  }
  const double updates = std::max(1, minibatches * config_.ppo.num_epochs);
  const double mean_kl = sums.kl / updates;
  stats.scalars = {sums.policy_loss / updates,
                   sums.value_loss / updates,
                   sums.entropy / updates,
                   mean_kl,
                   config_.ppo.lr,
                   kl_coeff_};
  kl_coeff_ = adapt_kl_coeff(kl_coeff_, mean_kl, config_.ppo.kl_target);
}

void PpoLstm::gather_chunks(std::span<const int> picked, ChunkBatch<float>& batch) const {
  const auto chunks = chunker_.chunks();
  const int steps = config_.max_seq_len;
  const Rollout& r = rollout_;
  gather_padded<float>(chunks, picked, fragment_, steps, obs_size_, r.observations().data(),
                       batch.obs.data());
  gather_padded<float>(chunks, picked, fragment_, steps, kActionCount, r.logits().data(),
                       batch.old_logits.data());
  gather_padded<int>(chunks, picked, fragment_, steps, 1, r.actions().data(), batch.actions.data());
  gather_padded<float>(chunks, picked, fragment_, steps, 1, r.log_probs().data(),
                       batch.old_logp.data());
  gather_padded<float>(chunks, picked, fragment_, steps, 1, r.advantages().data(),
                       batch.advantages.data());
  gather_padded<float>(chunks, picked, fragment_, steps, 1,
                       value_norm_ ? normalized_targets_.data() : r.value_targets().data(),
                       batch.value_targets.data());
  chunk_mask(chunks, picked, steps, batch.mask);
  for (size_t s = 0; s < picked.size(); ++s) {
    batch.h0.col(static_cast<nn::Index>(s)) = chunk_h0_.col(picked[s]);
    batch.c0.col(static_cast<nn::Index>(s)) = chunk_c0_.col(picked[s]);
  }
}

void PpoLstm::learn_minibatch(std::span<const int> picked, RecurrentLossTerms& sums) {
  const auto chunks = chunker_.chunks();
  int real_steps = 0;  // the minibatch's: every part's means run over all of them
  for (const int k : picked) real_steps += chunks[static_cast<size_t>(k)].length;
  const PpoConfig& ppo = config_.ppo;
  const RecurrentLossSettings settings{ppo.clip_param, ppo.vf_clip_param, ppo.vf_loss_coeff,
                                       ppo.entropy_coeff, kl_coeff_};
  const size_t parts = parts_.size();
  const int mean_over = parts > 1 ? real_steps : 0;  // one part: its own count, the same
  tbb::parallel_for(size_t{0}, parts, [&](size_t p) {
    MinibatchPart& part = *parts_[p];
    gather_chunks(minibatch_part(picked, parts, p), part.batch);
    LstmActorCritic<float>& net = part_net(p);
    net.params.zero_grad();
    part.terms = part.loss.compute(net, part.batch, settings, mean_over);
  });
  for (size_t p = 1; p < parts; ++p) {  // in a fixed order, so the sum has fixed bits
    const nn::ParameterSet<float>& replica = parts_[p]->replica->params;
    for (size_t i = 0; i < net_.params.size(); ++i) net_.params[i].grad += replica[i].grad;
  }
  if (ppo.grad_clip > 0) nn::clip_by_global_norm(net_.params, static_cast<float>(ppo.grad_clip));
  adam_.step(ppo.lr);
  for (size_t p = 1; p < parts; ++p) parts_[p]->replica->params.copy_values_from(net_.params);
  for (const auto& part : parts_) {
    sums.policy_loss += part->terms.policy_loss;
    sums.value_loss += part->terms.value_loss;
    sums.entropy += part->terms.entropy;
    sums.kl += part->terms.kl;
  }
}

void PpoLstm::save(h5::Location group) const {
  save_learner_checkpoint(group, net_.params, adam_, &rng_);
  h5::write_double_attr(group, "kl_coeff", kl_coeff_);
  save_value_norm(group, value_norm_);
}

void PpoLstm::load(h5::Location group) {
  load_learner_checkpoint(group, net_.params, adam_, &rng_);
  for (size_t p = 1; p < parts_.size(); ++p)
    parts_[p]->replica->params.copy_values_from(net_.params);
  kl_coeff_ = h5::read_double_attr(group, "kl_coeff");
  load_value_norm(group, value_norm_);  // checkpoints from before its default too
}

void PpoLstm::save_recurrent_state(h5::Location group) const {
  write_state(group, "h", h_);
  write_state(group, "c", c_);
}

void PpoLstm::load_recurrent_state(h5::Location group) {
  const auto h = read_state(group, "h", h_);  // both checked before either is copied
  const auto c = read_state(group, "c", c_);
  std::copy(h.data.begin(), h.data.end(), h_.data());
  std::copy(c.data.begin(), c.data.end(), c_.data());
}

void PpoLstm::save_sampler(h5::Location group) const {
  save_recurrent_state(h5::require_group(group, "recurrent"));
  save_vec_env_state(h5::require_group(group, "envs"), envs_);
}

void PpoLstm::load_sampler(h5::Location group) {
  load_vec_env_state(h5::open_group(group, "envs"), envs_);
  load_recurrent_state(h5::open_group(group, "recurrent"));
}

std::unique_ptr<Policy> PpoLstm::make_policy(bool stochastic) const {
  return std::make_unique<LstmPolicy>(net_, stochastic);
}

void register_ppo_lstm(Registry& registry) {
  registry.add_algorithm({
      .name = "ppo-lstm",
      .description =
          "PPO, dense trunk then an LSTM shared by the policy and value heads (RLlib use_lstm)",
      .key_section = "ppo_lstm",
      .declare_keys = declare_ppo_lstm_keys,
      .make = [](const TrainContext& c) { return std::make_unique<PpoLstm>(c); },
      .relative_cost = 1.9,
  });
}

}  // namespace uavmarl
