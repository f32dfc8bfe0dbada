#include "algorithms/ppo/ppo.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "algorithms/common/actor_critic.h"
#include "algorithms/common/learner_checkpoint.h"
#include "algorithms/common/minibatch_parts.h"
#include "algorithms/common/net_policy.h"
#include "algorithms/common/normalizer_io.h"
#include "algorithms/common/shared_trunk_net.h"
#include "algorithms/ppo/ppo_loss.h"
#include "core/checkpoint/vec_env_state.h"
#include "core/env/global_state.h"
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
constexpr uint64_t kPolicyStream = 0x70706f;  // "ppo": the evaluation policy's own stream

// The network's input rows: the observation, or [observation ; global state].
int input_size(const EnvConfig& env, const PpoVariant& variant) {
  const int obs_size = Env::observation_size(env);
  return variant.centralised_critic ? obs_size + global_state_size(env) : obs_size;
}

std::unique_ptr<PolicyValueNet> make_net(const TrainContext& context, const PpoConfig& config,
                                         const PpoVariant& variant) {
  const int obs_size = Env::observation_size(context.env);
  const uint64_t seed = derive_seed(context.seed, kInitStream);
  const nn::Precision precision = nn::precision_from(context.config);
  if (variant.shared_trunk) {
    return std::make_unique<SharedTrunkActorCritic>(obs_size, config.hidden, seed, precision);
  }
  return std::make_unique<ActorCritic>(obs_size, config.hidden, seed, precision,
                                       input_size(context.env, variant));
}

}  // namespace

Ppo::Ppo(const TrainContext& context, const PpoVariant& variant)
    : config_(ppo_config_from(context.config, variant.section)),
      train_(train_settings_from(context.config)),
      rng_(derive_seed(context.seed, kSampleStream)),
      net_(make_net(context, config_, variant)),
      adam_(net_->params()),
      envs_(context.env, context.scenario, train_.envs(), derive_seed(context.seed, kEnvStream)),
      rollout_(envs_.agents(), ppo_fragment_length(config_, train_, context.env.fleet_size),
               input_size(context.env, variant), variant.centralised_critic),
      kl_coeff_(config_.kl_coeff),
      obs_size_(rollout_.observation_size()),
      surrogate_(variant.surrogate) {
  check_shaping_gamma(context.env, config_.gamma, variant.section + ".gamma");
  if (variant.shared_trunk && variant.centralised_critic) {
    throw std::logic_error("Ppo: a shared trunk cannot have a centralised critic");
  }
  const int64_t samples = rollout_.samples();
  if (samples < config_.minibatch_size) {
    throw UsageError(variant.section + ".minibatch_size = " +
                     std::to_string(config_.minibatch_size) + " is larger than an iteration's " +
                     std::to_string(samples) + " samples (" + variant.section +
                     ".train_batch_size, train.workers x train.envs_per_worker, fleet.size); "
                     "allowed: at most " +
                     std::to_string(samples));
  }
  if (config_.minibatch_shards > config_.minibatch_size) {
    throw UsageError(variant.section +
                     ".minibatch_shards = " + std::to_string(config_.minibatch_shards) +
                     " is more than the " + std::to_string(config_.minibatch_size) +
                     " samples of a minibatch (" + variant.section + ".minibatch_size)");
  }
  order_.resize(static_cast<size_t>(samples));
  const auto part_capacity = static_cast<int>(  // part 0 is the longest
      minibatch_part_size(config_.minibatch_size, config_.minibatch_shards, 0));
  for (int p = 0; p < config_.minibatch_shards; ++p) {
    std::unique_ptr<PolicyValueNet> replica;
    if (p > 0) {
      replica = make_net(context, config_, variant);
      replica->params().copy_values_from(net_->params());
    }
    parts_.emplace_back(net_.get(), std::move(replica), obs_size_, part_capacity);
  }
  part_sums_.resize(parts_.size());
  if (variant.centralised_critic) envs_.enable_centralised_inputs();
  if (variant.vf_normalize) {
    value_norm_.emplace();
    normalized_targets_.resize(static_cast<size_t>(samples));
  }
  if (variant.obs_normalize) {
    obs_norm_ = std::make_shared<ObsNormalizer>(obs_size_);
    net_model_ = std::make_unique<FeedForwardModel>(*net_);
    normalizing_model_ =
        std::make_unique<NormalizingModel>(*net_model_, *obs_norm_, rollout_.agents());
  }
  envs_.reset();
}

std::vector<std::string> Ppo::scalar_names() const {
  return {"policy_loss",   "value_loss",         "entropy",           "kl",
          "learning_rate", "kl_coeff",           "approx_kl",         "clip_fraction",
          "grad_norm",     "explained_variance", "value_target_mean", "value_target_std",
          "advantage_std"};
}

IterationStats Ppo::train_iteration() {
  IterationStats stats;
  const ValueNormalizer* value_norm = value_norm_ ? &*value_norm_ : nullptr;
  if (obs_norm_) {
    // Sampled and learned under one frozen scale; the batch's raw observations join the
    // moments, and the next iteration's scale is frozen after learning.
    rollout_.collect(envs_, *normalizing_model_, rng_, stats, value_norm);
    obs_norm_->update(rollout_.observations());
    rollout_.normalize_observations(*obs_norm_);
  } else {
    rollout_.collect(envs_, *net_, rng_, stats, value_norm);
  }
  rollout_.compute_gae(config_.gamma, config_.lambda);
  const BatchStats batch =
      batch_stats(rollout_.values(), rollout_.value_targets(), rollout_.advantages());
  rollout_.standardize_advantages();
  if (value_norm_) {  // this batch's targets join the moments before the critic learns them
    value_norm_->update(rollout_.value_targets());
    value_norm_->normalize(rollout_.value_targets(), normalized_targets_);
  }
  learn(stats, batch);
  if (obs_norm_) obs_norm_->freeze();
  return stats;
}

void Ppo::learn(IterationStats& stats, const BatchStats& batch) {
  const int m = config_.minibatch_size;
  const int64_t minibatches = rollout_.samples() / m;
  LearnTotals totals;
  for (size_t k = 0; k < order_.size(); ++k) order_[k] = static_cast<int>(k);
  for (int epoch = 0; epoch < config_.num_epochs; ++epoch) {
    for (size_t k = order_.size() - 1; k > 0; --k) {  // reshuffle each epoch
      std::swap(order_[k], order_[rng_.below(static_cast<uint32_t>(k + 1))]);
    }
    for (int64_t b = 0; b < minibatches; ++b) {
      learn_minibatch(std::span(order_).subspan(b * m, m), totals);
    }
  }
  const double updates = std::max<int64_t>(1, minibatches * config_.num_epochs);
  const PpoMinibatchPart::Sums& sums = totals.sums;
  const double mean_kl = sums.kl / updates;
  stats.scalars = {sums.policy_loss / updates,
                   sums.value_loss / updates,
                   sums.entropy / updates,
                   mean_kl,
                   config_.lr,
                   kl_coeff_,
                   sums.approx_kl / updates,
                   sums.clipped / updates,
                   totals.grad_norm / updates,
                   batch.explained_variance,
                   batch.value_target_mean,
                   batch.value_target_std,
                   batch.advantage_std};
  kl_coeff_ = adapt_kl_coeff(kl_coeff_, mean_kl, config_.kl_target);  // RLlib's, on the mean KL
}

void Ppo::learn_minibatch(std::span<const int> indices, LearnTotals& totals) {
  const double inv_m = 1.0 / static_cast<double>(indices.size());
  const size_t parts = parts_.size();
  for (PpoMinibatchPart& part : parts_) part.net().params().zero_grad();
  tbb::parallel_for(size_t{0}, parts, [&](size_t p) {
    part_sums_[p] = parts_[p].accumulate_gradient(
        rollout_,
        value_norm_ ? std::span<const float>(normalized_targets_) : rollout_.value_targets(),
        minibatch_part(indices, parts, p), inv_m, config_, kl_coeff_, surrogate_);
  });
  nn::ParameterSet<float>& params = net_->params();
  for (size_t p = 1; p < parts; ++p) {  // in a fixed order, so the sum has fixed bits
    const nn::ParameterSet<float>& replica = parts_[p].net().params();
    for (size_t i = 0; i < params.size(); ++i) params[i].grad += replica[i].grad;
  }
  totals.grad_norm += config_.grad_clip > 0
                          ? nn::clip_by_global_norm(params, static_cast<float>(config_.grad_clip))
                          : nn::global_grad_norm(params);
  adam_.step(config_.lr);
  for (size_t p = 1; p < parts; ++p) parts_[p].net().params().copy_values_from(params);
  PpoMinibatchPart::Sums& sums = totals.sums;
  for (const PpoMinibatchPart::Sums& part : part_sums_) {
    sums.policy_loss += part.policy_loss;
    sums.value_loss += part.value_loss;
    sums.entropy += part.entropy;
    sums.kl += part.kl;
    sums.clipped += part.clipped;
    sums.approx_kl += part.approx_kl;
  }
}

void Ppo::save(h5::Location group) const {
  save_learner_checkpoint(group, net_->params(), adam_, &rng_);
  h5::write_double_attr(group, "kl_coeff", kl_coeff_);
  save_value_norm(group, value_norm_);
  if (obs_norm_) save_obs_norm(group, *obs_norm_);
}

void Ppo::load(h5::Location group) {
  load_learner_checkpoint(group, net_->params(), adam_, &rng_);
  for (size_t p = 1; p < parts_.size(); ++p)
    parts_[p].net().params().copy_values_from(net_->params());
  kl_coeff_ = h5::read_double_attr(group, "kl_coeff");
  load_value_norm(group, value_norm_);  // ppo-large's checkpoints from before its default
  if (obs_norm_) load_obs_norm(group, *obs_norm_);
}

void Ppo::save_sampler(h5::Location group) const {
  save_vec_env_state(h5::require_group(group, "envs"), envs_);
}

void Ppo::load_sampler(h5::Location group) {
  load_vec_env_state(h5::open_group(group, "envs"), envs_);
}

std::unique_ptr<Policy> Ppo::make_policy(bool stochastic) const {
  // The policy keeps its own copy of the normaliser: training goes on changing this one.
  std::shared_ptr<const ObsNormalizer> norm;
  if (obs_norm_) norm = std::make_shared<const ObsNormalizer>(*obs_norm_);
  return std::make_unique<NetPolicy>(net_->share_parameters(), stochastic, kPolicyStream,
                                     std::move(norm));
}

void register_ppo(Registry& registry) {
  registry.add_algorithm({
      .name = "ppo",
      .description =
          "PPO, separate actor and critic MLPs (RLlib's but 7 keys: algorithms/LEARNING.md)",
      .key_section = "ppo",
      .declare_keys =
          [](config::Schema& schema) {
            declare_ppo_keys(schema);
            // Off by default (RLlib has no value normalisation); mappo's is on. An ablation
            // row of algorithms/LEARNING.md tests it on ppo alone.
            declare_vf_normalize_key(schema, "ppo", false);
            declare_obs_normalize_key(schema, "ppo");
          },
      .make =
          [](const TrainContext& c) {
            PpoVariant variant;
            variant.vf_normalize = c.config.get_bool("ppo.vf_normalize");
            variant.obs_normalize = c.config.get_bool("ppo.obs_normalize");
            return std::make_unique<Ppo>(c, variant);
          },
      .relative_cost = 1.0,
  });
  registry.add_algorithm({
      .name = "ppo-large",
      .description = "PPO, actor and critic share a 512-512-256 trunk (RLlib vf_share_layers)",
      .key_section = "ppo_large",
      .declare_keys =
          [](config::Schema& schema) {
            // ppo's working defaults on the shared trunk, the critic's targets normalised
            // so that the value loss at weight 1 does not swamp the policy's gradient in
            // the trunk (algorithms/LEARNING.md).
            PpoConfig defaults;
            defaults.hidden = {512, 512, 256};
            declare_ppo_keys(schema, "ppo_large", defaults,
                             "Hidden layer sizes of the trunk shared by actor and critic, "
                             "comma-separated");
            declare_vf_normalize_key(schema, "ppo_large", true);
            declare_obs_normalize_key(schema, "ppo_large");
          },
      .make =
          [](const TrainContext& c) {
            PpoVariant variant{.section = "ppo_large", .shared_trunk = true};
            variant.vf_normalize = c.config.get_bool("ppo_large.vf_normalize");
            variant.obs_normalize = c.config.get_bool("ppo_large.obs_normalize");
            return std::make_unique<Ppo>(c, variant);
          },
      .relative_cost = 1.1,
  });
}

}  // namespace uavmarl
