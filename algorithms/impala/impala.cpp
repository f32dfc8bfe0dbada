#include "algorithms/impala/impala.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/common/learner_checkpoint.h"
#include "algorithms/common/net_policy.h"
#include "algorithms/common/vtrace.h"
#include "algorithms/impala/impala_policy_loss.h"
#include "core/error.h"
#include "core/io/attribute.h"
#include "core/io/group.h"
#include "core/nn/grad_clip.h"
#include "core/nn/precision.h"
#include "core/registry.h"
#include "core/train/shaping_gamma.h"

namespace uavmarl {
namespace {

constexpr uint64_t kInitStream = 1;
constexpr uint64_t kPolicyStream = 0x696d70;  // "imp": the evaluation policy's own stream
using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Whole fragments until the batch has train_batch_size steps, as RLlib's learner
// concatenates them.
int batch_fragments_for(const ImpalaConfig& c, const TrainSettings& t, int fleet) {
  int64_t per_fragment = static_cast<int64_t>(c.rollout_fragment_length) * t.envs_per_worker;
  if (t.count_steps_by == StepCount::kAgentSteps) per_fragment *= fleet;
  return static_cast<int>((c.train_batch_size + per_fragment - 1) / per_fragment);
}

}  // namespace

Impala::Impala(const TrainContext& context, const std::string& prefix,
               std::unique_ptr<VtracePolicyLoss> policy_loss)
    : config_(impala_config_from(context.config, prefix)),
      train_(train_settings_from(context.config)),
      net_(Env::observation_size(context.env), config_.hidden,
           derive_seed(context.seed, kInitStream), nn::precision_from(context.config)),
      adam_(net_.params()),
      loss_(policy_loss ? std::move(policy_loss) : std::make_unique<ImpalaPolicyLoss>()),
      obs_size_(Env::observation_size(context.env)),
      batch_fragments_(batch_fragments_for(config_, train_, context.env.fleet_size)),
      bootstrap_net_(net_.share_parameters()) {
  check_shaping_gamma(context.env, config_.gamma, prefix + ".gamma");
  loss_->start(net_.params());
  weights_ = std::make_unique<WeightBroadcast>(net_.params(), "actor/");
  ActorPoolSettings pool;
  pool.actors = train_.workers;
  pool.envs_per_actor = train_.envs_per_worker;
  pool.fragment_steps = config_.rollout_fragment_length;
  pool.queue_capacity = config_.learner_queue_size;
  pool.batch_fragments = batch_fragments_;
  pool.deterministic = train_.deterministic;
  // The actors' copies of the policy take the run's precision too, as ppo's sampling does;
  // an actor's batch (its environments x UAVs) stays fp32 up to nn::kFp32MaxBatch columns.
  actors_ =
      std::make_unique<ActorPool>(context, pool,
                                  nn::MlpSpec::tanh_net(obs_size_, config_.hidden, kActionCount,
                                                        nn::precision_from(context.config)),
                                  *weights_, context.seed);
  batch_.reserve(batch_fragments_);
  const int n = config_.rollout_fragment_length * train_.envs_per_worker * context.env.fleet_size;
  logp_.resize(n);
  entropy_.resize(n);
  coeff_.resize(n);
  values_.resize(n);
  next_values_.resize(n);
  vs_.resize(n);
  pg_advantages_.resize(n);
  logits_grad_.resize(kActionCount, n);
  value_grad_.resize(1, n);
  extra_values_.resize(RolloutFragment::extra_columns(
      config_.rollout_fragment_length, train_.envs_per_worker * context.env.fleet_size,
      context.env.max_steps));
  last_mark_ = Clock::now();
}

Impala::~Impala() { actors_->stop(); }

std::vector<std::string> Impala::scalar_names() const {
  std::vector<std::string> names = {
      "policy_loss",           "value_loss",      "entropy",        "kl",
      "learning_rate",         "policy_lag_mean", "policy_lag_max", "actor_blocked_fraction",
      "learner_wait_fraction", "weights_version"};
  for (auto& name : loss_->scalar_names()) names.push_back(name);
  return names;
}

IterationStats Impala::train_iteration() {
  const auto start = Clock::now();
  Clock::duration waited{};
  actors_->next_batch(fragments_consumed_, batch_, waited);
  IterationStats stats;
  double lag_sum = 0, lag_max = 0;
  for (const RolloutFragment* f : batch_) {
    stats.env_steps += static_cast<int64_t>(f->steps) * f->envs;
    stats.agent_steps += f->samples();
    stats.episodes.insert(stats.episodes.end(), f->episodes.begin(), f->episodes.end());
    const double lag = static_cast<double>(version_ - f->weights_version);
    lag_sum += lag;
    lag_max = std::max(lag_max, lag);
  }
  const double lag_mean = lag_sum / static_cast<double>(batch_.size());
  fragments_consumed_ += static_cast<int64_t>(batch_.size());

  LossSums mean;
  LossSums pass;
  for (int epoch = 0; epoch < config_.num_epochs; ++epoch) {
    pass = train_pass();
    mean.policy_loss += pass.policy_loss / config_.num_epochs;
    mean.value_loss += pass.value_loss / config_.num_epochs;
    mean.entropy += pass.entropy / config_.num_epochs;
    mean.kl += pass.kl / config_.num_epochs;
    mean.extra += pass.extra / config_.num_epochs;
  }
  actors_->release(batch_);
  ++version_;
  if (version_ % config_.broadcast_interval == 0) weights_->publish(version_);
  loss_->after_update(net_.params(), pass);

  const auto end = Clock::now();
  const double interval_s = seconds(end - last_mark_);
  last_mark_ = end;
  const double blocked_s = seconds(actors_->take_blocked_time());
  const double blocked =
      asynchronous() ? std::min(1.0, blocked_s / (actor_threads() * std::max(interval_s, 1e-9)))
                     : 0.0;
  const double iteration_s = std::max(seconds(end - start), 1e-9);
  stats.scalars = {mean.policy_loss,
                   mean.value_loss,
                   mean.entropy,
                   loss_->reports_kl() ? mean.kl : std::numeric_limits<double>::quiet_NaN(),
                   config_.lr,
                   lag_mean,
                   lag_max,
                   blocked,
                   std::min(1.0, seconds(waited) / iteration_s),
                   static_cast<double>(version_)};
  loss_->append_scalars(mean, stats.scalars);
  return stats;
}

LossSums Impala::train_pass() {
  net_.params().zero_grad();
  LossSums sums;
  const double inv_samples = 1.0 / (static_cast<double>(batch_.size()) * batch_[0]->samples());
  for (const RolloutFragment* fragment : batch_) learn_fragment(*fragment, inv_samples, sums);
  if (config_.grad_clip > 0) nn::clip_by_global_norm(net_.params(), config_.grad_clip);
  adam_.step(config_.lr);
  return sums;
}

void Impala::learn_fragment(const RolloutFragment& f, double inv_samples, LossSums& sums) {
  const int n = f.samples();
  const nn::ConstMatrixMap<float> obs(f.obs.data(), obs_size_, n);
  if (f.extra_count > 0) {
    const nn::ConstMatrixMap<float> extra(f.extra_obs.data(), obs_size_, f.extra_count);
    const auto extra_values = bootstrap_net_->forward_values(extra);
    for (int j = 0; j < f.extra_count; ++j) extra_values_[j] = extra_values(0, j);
  }
  const PolicyValue out = net_.forward(obs);
  for (int k = 0; k < n; ++k) values_[k] = out.values(0, k);
  for (int k = 0; k < n; ++k) {
    const int ref = f.next_ref[k];
    next_values_[k] = ref == RolloutFragment::kNoBootstrap ? 0.0f
                      : ref < n                            ? values_[ref]
                                                           : extra_values_[ref - n];
  }
  current_.set_logits(out.logits);
  current_.log_prob(f.actions, logp_);
  current_.entropy(entropy_);
  const std::span<const float> target_logp =
      loss_->begin_fragment(f, obs, current_, {logp_.data(), static_cast<size_t>(logp_.size())});
  for (int a = 0; a < f.agents; ++a) {
    const size_t first = static_cast<size_t>(a) * f.steps;
    const auto part = [&](const auto& v) { return std::span(v).subspan(first, f.steps); };
    const VtraceInputs in{part(f.behaviour_logp), target_logp.subspan(first, f.steps),
                          part(f.rewards),        part(values_),
                          part(next_values_),     part(f.terminated),
                          part(f.episode_end)};
    compute_vtrace(in, config_.gamma, std::span(vs_).subspan(first, f.steps),
                   std::span(pg_advantages_).subspan(first, f.steps));
  }

  for (int k = 0; k < n; ++k) {
    const PolicyTerm term =
        loss_->term({k, pg_advantages_[k], logp_(k), f.behaviour_logp[k], inv_samples}, sums);
    sums.policy_loss += term.loss * inv_samples;
    coeff_(k) = static_cast<float>(term.dloss_dlogp * inv_samples);
    sums.entropy += entropy_(k) * inv_samples;
  }
  logits_grad_.setZero();
  current_.add_log_prob_grad(f.actions, coeff_, logits_grad_);
  if (config_.entropy_coeff > 0) {
    coeff_.setConstant(static_cast<float>(-config_.entropy_coeff * inv_samples));
    current_.add_entropy_grad(coeff_, logits_grad_);
  }
  loss_->finish_fragment(current_, inv_samples, logits_grad_, sums);

  for (int k = 0; k < n; ++k) {
    const VtraceValueTerm term = vtrace_value_term(values_[k], vs_[k]);
    sums.value_loss += term.loss * inv_samples;
    value_grad_(0, k) = static_cast<float>(config_.vf_loss_coeff * term.dloss_dvalue * inv_samples);
  }
  net_.backward(logits_grad_, value_grad_);
}

void Impala::save(h5::Location group) const {
  save_learner_checkpoint(group, net_.params(), adam_, nullptr);
  h5::write_int_attr(group, "weights_version", version_);
  h5::write_int_attr(group, "fragments_consumed", fragments_consumed_);
  loss_->save(group);
}

void Impala::load(h5::Location group) {
  load_learner_checkpoint(group, net_.params(), adam_, nullptr);
  version_ = h5::read_int_attr(group, "weights_version");
  fragments_consumed_ = h5::read_int_attr(group, "fragments_consumed");
  // Actors sample with the loaded weights. With broadcast_interval > 1 the run's last
  // broadcast may have been older than these, so only interval 1 resumes bit for bit.
  weights_->publish(version_ - version_ % config_.broadcast_interval);
  loss_->load(group);
}

void Impala::save_sampler(h5::Location group) const { actors_->save(group); }

void Impala::load_sampler(h5::Location group) { actors_->load(group); }

std::unique_ptr<Policy> Impala::make_policy(bool stochastic) const {
  return std::make_unique<NetPolicy>(net_.share_parameters(), stochastic, kPolicyStream);
}

void register_impala(Registry& registry) {
  registry.add_algorithm({
      .name = "impala",
      .description = "IMPALA: asynchronous actors, V-trace learner (RLlib defaults)",
      .key_section = "impala",
      .declare_keys = [](config::Schema& schema) { declare_impala_keys(schema, "impala"); },
      .make = [](const TrainContext& c) { return std::make_unique<Impala>(c); },
      .extra_threads = [](const config::Config& config,
                          int threads) { return actor_thread_count(config, threads); },
      .relative_cost = 0.25,
  });
}

}  // namespace uavmarl
