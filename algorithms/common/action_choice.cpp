#include "algorithms/common/action_choice.h"

namespace uavmarl {

void ActionChoice::begin_episode(uint64_t seed, int fleet) {
  rng_.reseed(seed);
  chosen_.resize(fleet);
}

void ActionChoice::choose(const nn::ConstMatrixRef<float>& logits, std::span<int8_t> actions) {
  distribution_.set_logits(logits);
  if (stochastic_) {
    distribution_.sample(rng_, chosen_);
  } else {
    distribution_.argmax(chosen_);
  }
  for (size_t i = 0; i < actions.size(); ++i) actions[i] = static_cast<int8_t>(chosen_[i]);
}

}  // namespace uavmarl
