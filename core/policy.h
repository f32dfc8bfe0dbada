// The interface every acting policy implements, heuristic or learned. A policy instance
// serves one environment at a time; begin_episode() receives the episode's seed so a
// stochastic policy's choices are a pure function of it, whatever thread runs it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "core/env/env.h"

namespace uavmarl {

struct PolicyContext {
  const EnvConfig& env_config;
  const Scenario& scenario;
  bool stochastic = false;  // learned policies: sample instead of argmax
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual void begin_episode(const Env& env, uint64_t episode_seed) = 0;
  // observations: fleet_size x observation_size row-major (the env's current ones);
  // heuristics may read the full state through `env` instead.
  virtual void act(const Env& env, std::span<const float> observations,
                   std::span<int8_t> actions) = 0;
};

using PolicyFactory = std::function<std::unique_ptr<Policy>(const PolicyContext&)>;

}  // namespace uavmarl
