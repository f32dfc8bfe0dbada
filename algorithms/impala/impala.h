// IMPALA (algorithms/README.md, "IMPALA" and "Asynchrony, made real"), as RLlib runs it with one
// learner: train.workers actors (ActorPool) sample fragments of rollout_fragment_length
// steps per environment with the newest weights they have received and queue them; one
// train_iteration() is one learner update: it takes whole fragments until it has
// train_batch_size steps (counted as train.count_steps_by), computes the values of every
// state with its current critic (the bootstrap values too, as the IMPALA paper's learner
// does), V-trace per agent and fragment, then num_epochs full-batch passes of
//   pi_loss + vf_loss_coeff vf_loss - entropy_coeff mean(H)
// with global-norm clipping and Adam, and publishes the weights as version v + 1 every
// broadcast_interval updates. The policy lag of each fragment (v minus the version that
// sampled it), the actors' time blocked on the full queue and the learner's time waiting
// for fragments go to the learning curve.
//
// train.deterministic = true (and --threads 1) runs actors and learner in lock-step: the
// batch's fragments are sampled with the weights of the last broadcast, then trained on,
// so the lag is (v mod broadcast_interval): 0 with the defaults; the learner's wait is then
// the time the batch took to sample, and no actor ever blocks.
//
// Checkpoints: save() holds the parameters, Adam, the weights version and the schedule's
// position (the learner draws no random numbers; the actors' generators are sampler
// state); save_sampler() every actor's environments and generator (ActorPool). Resuming
// repeats a run bit for bit in lock-step mode with broadcast_interval 1.
//
// Appo derives from this class and replaces the policy term (virtual hooks below).
#pragma once

#include <chrono>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "algorithms/common/actor_critic.h"
#include "algorithms/common/actor_pool.h"
#include "algorithms/common/rollout_fragment.h"
#include "algorithms/common/weight_broadcast.h"
#include "algorithms/impala/impala_config.h"
#include "algorithms/impala/impala_loss.h"
#include "core/algorithm.h"
#include "core/nn/adam.h"
#include "core/nn/categorical.h"
#include "core/train/train_keys.h"

namespace uavmarl {

class Impala : public Algorithm {
 public:
  explicit Impala(const TrainContext& context, const std::string& prefix = "impala");
  ~Impala() override;

  IterationStats train_iteration() override;
  std::vector<std::string> scalar_names() const override;
  void save(h5::Location group) const override;
  void load(h5::Location group) override;
  void save_sampler(h5::Location group) const override;
  void load_sampler(h5::Location group) override;
  std::unique_ptr<Policy> make_policy(bool stochastic) const override;

  int fragments_per_batch() const { return batch_fragments_; }
  int64_t weights_version() const { return version_; }
  bool asynchronous() const { return actors_->asynchronous(); }
  int actor_threads() const { return actors_->actor_threads(); }
  // Stops the actor threads (the destructor does too).
  void stop_actors() { actors_->stop(); }

 protected:
  // Sums over one pass of the batch, each already divided by the batch's samples.
  struct PassSums {
    double policy_loss = 0, value_loss = 0, entropy = 0, kl = 0, extra = 0;
  };

  // Called before V-trace on each fragment, with its observations as a matrix.
  virtual void begin_fragment(const RolloutFragment& fragment,
                              const nn::ConstMatrixMap<float>& obs) {
    (void)fragment;
    (void)obs;
  }
  // V-trace's target policy log-probabilities of the fragment's actions: the learner's
  // own (IMPALA).
  virtual std::span<const float> vtrace_target_logp() const {
    return {logp_.data(), static_cast<size_t>(logp_.size())};
  }
  // Sample K's policy loss and d loss / d logp; SUMS.extra may accumulate an algorithm's
  // own statistic (already divided by the batch's samples: INV_SAMPLES).
  virtual PolicyTerm policy_term(int k, double pg_advantage, double logp, double behaviour_logp,
                                 double inv_samples, PassSums& sums);
  // Adds any further gradient into LOGITS_GRAD (the policy distribution is current_) and
  // the KL the curve reports into SUMS.kl.
  virtual void add_policy_extras(double inv_samples, nn::MatrixRef<float> logits_grad,
                                 PassSums& sums) {
    (void)inv_samples;
    (void)logits_grad;
    (void)sums;
  }
  // IMPALA computes no KL: its column is NaN.
  virtual bool computes_kl() const { return false; }
  // After each learner update (version_ already incremented).
  virtual void after_update(const PassSums& last_pass) { (void)last_pass; }
  // Scalars after the shared ones; in the order of extra_scalar_names().
  virtual std::vector<std::string> extra_scalar_names() const { return {}; }
  virtual void append_extra_scalars(const PassSums& mean, std::vector<double>& out) const {
    (void)mean;
    (void)out;
  }

  ImpalaConfig config_;
  TrainSettings train_;
  ActorCritic net_;
  nn::Adam<float> adam_;
  int64_t version_ = 0;             // learner updates so far
  nn::Categorical<float> current_;  // the learner's policy on the fragment being trained

 private:
  PassSums train_pass();
  void learn_fragment(const RolloutFragment& fragment, double inv_samples, PassSums& sums);

  int obs_size_ = 0;
  int batch_fragments_ = 1;
  int64_t fragments_consumed_ = 0;                 // the lock-step schedule's position
  std::unique_ptr<PolicyValueNet> bootstrap_net_;  // the same weights, its own buffers
  std::unique_ptr<WeightBroadcast> weights_;
  std::unique_ptr<ActorPool> actors_;
  std::vector<RolloutFragment*> batch_;
  std::chrono::steady_clock::time_point last_mark_;

  // Per-fragment scratch, sized once.
  nn::Vector<float> logp_, entropy_, coeff_;
  std::vector<float> values_, next_values_, vs_, pg_advantages_, extra_values_;
  nn::Matrix<float> logits_grad_, value_grad_;
};

void register_impala(class Registry& registry);

}  // namespace uavmarl
