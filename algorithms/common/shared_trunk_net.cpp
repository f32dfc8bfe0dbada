#include "algorithms/common/shared_trunk_net.h"

#include "core/env/env.h"
#include "core/random/rng.h"

namespace uavmarl {
namespace {

// Every hidden layer, the last included, with tanh: the heads sit on the last one.
nn::MlpSpec trunk_spec(int observation_size, const std::vector<int>& hidden,
                       nn::Precision precision) {
  nn::MlpSpec spec = nn::MlpSpec::tanh_net(observation_size, hidden, 1, precision);
  spec.output_size = spec.hidden_sizes.back();
  spec.hidden_sizes.pop_back();
  spec.output_activation = nn::Activation::kTanh;
  return spec;
}

}  // namespace

SharedTrunkActorCritic::SharedTrunkActorCritic(int observation_size, const std::vector<int>& hidden,
                                               uint64_t init_seed, nn::Precision precision)
    : owned_(std::make_unique<nn::ParameterSet<float>>()),
      params_(owned_.get()),
      trunk_(*params_, "trunk", trunk_spec(observation_size, hidden, precision)),
      logits_head_(*params_, "logits", trunk_.output_size(), kActionCount,
                   nn::Activation::kIdentity, true, precision),
      value_head_(*params_, "value", trunk_.output_size(), 1, nn::Activation::kIdentity, true,
                  precision),
      trunk_grad_(trunk_.output_size()) {
  trunk_.layer(trunk_.num_layers() - 1).set_bf16_output(true);
  Rng init_rng(init_seed);
  trunk_.init_normc(init_rng, 1.0f, 1.0f);
  logits_head_.init_normc(init_rng, 0.01f);
  value_head_.init_normc(init_rng, 1.0f);
}

SharedTrunkActorCritic::SharedTrunkActorCritic(const SharedTrunkActorCritic& other)
    : params_(other.params_),
      trunk_(other.trunk_.share_parameters()),
      logits_head_(other.logits_head_.share_parameters()),
      value_head_(other.value_head_.share_parameters()),
      trunk_grad_(other.trunk_.output_size()) {}

void SharedTrunkActorCritic::resize_batch(nn::Index batch) {
  trunk_.resize_batch(batch);
  logits_head_.resize_batch(batch);
  value_head_.resize_batch(batch);
  trunk_grad_.resize(batch);
}

PolicyValue SharedTrunkActorCritic::forward(const nn::ConstMatrixRef<float>& obs) {
  const auto features = trunk_.forward(obs);
  return {logits_head_.forward(features, features_bf16()),
          value_head_.forward(features, features_bf16())};
}

nn::ConstMatrixMap<float> SharedTrunkActorCritic::forward_logits(
    const nn::ConstMatrixRef<float>& obs) {
  const auto features = trunk_.forward(obs);
  return logits_head_.forward(features, features_bf16());
}

nn::ConstMatrixMap<float> SharedTrunkActorCritic::forward_values(
    const nn::ConstMatrixRef<float>& obs) {
  const auto features = trunk_.forward(obs);
  return value_head_.forward(features, features_bf16());
}

const nn::Bf16Matrix* SharedTrunkActorCritic::features_bf16() const {
  return trunk_.layer(trunk_.num_layers() - 1).output_bf16();
}

void SharedTrunkActorCritic::backward(const nn::ConstMatrixRef<float>& logits_grad,
                                      const nn::ConstMatrixRef<float>& value_grad) {
  logits_head_.backward(logits_grad);
  value_head_.backward(value_grad);
  trunk_grad_.resize(logits_head_.input_grad().cols());
  trunk_grad_.view().noalias() = logits_head_.input_grad() + value_head_.input_grad();
  trunk_.backward(trunk_grad_.view());
}

std::unique_ptr<PolicyValueNet> SharedTrunkActorCritic::share_parameters() const {
  return std::unique_ptr<PolicyValueNet>(new SharedTrunkActorCritic(*this));
}

}  // namespace uavmarl
