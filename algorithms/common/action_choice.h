// How a trained policy turns its logits into a UAV's action in evaluation (NetPolicy,
// LstmPolicy): the most likely action, or one drawn from the distribution with an Rng
// reseeded at every episode start, each UAV in order; then the int8 the Env takes.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/nn/categorical.h"
#include "core/random/rng.h"

namespace uavmarl {

class ActionChoice {
 public:
  explicit ActionChoice(bool stochastic) : stochastic_(stochastic) {}

  // SEED: the episode's stream for sampling; FLEET: the UAVs acting each step.
  void begin_episode(uint64_t seed, int fleet);
  // LOGITS: 5 x fleet. Writes one action per UAV into ACTIONS.
  void choose(const nn::ConstMatrixRef<float>& logits, std::span<int8_t> actions);

 private:
  bool stochastic_;
  Rng rng_;
  nn::Categorical<float> distribution_;
  std::vector<int> chosen_;
};

}  // namespace uavmarl
