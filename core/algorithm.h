// The interface every learning algorithm implements (algorithms/README.md). One shared policy
// for every UAV: the algorithm samples the environments, learns, and can hand out a
// Policy that acts with its current weights. A run is a pure function of the
// configuration and seed, whatever the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/config/config.h"
#include "core/config/schema.h"
#include "core/env/episode_metrics.h"
#include "core/env/scenario.h"
#include "core/io/location.h"
#include "core/policy.h"

namespace uavmarl {

struct TrainContext {
  const config::Config& config;
  EnvConfig env;
  std::shared_ptr<const Scenario> scenario;
  uint64_t seed = 0;
  // The OS threads the run may hold in all: its caller's and any it starts itself (the
  // asynchronous actors of IMPALA and APPO); 0: the calling arena's concurrency. `train`
  // gives --threads; a sweep gives each cell its share of --threads while the cell's TBB
  // work runs in the sweep's shared arena, whose concurrency is then no budget of the cell.
  int threads = 0;
};

// What one training iteration did.
struct IterationStats {
  int64_t env_steps = 0;                 // environment steps sampled in this iteration
  int64_t agent_steps = 0;               // UAV actions sampled in this iteration
  std::vector<EpisodeMetrics> episodes;  // episodes that finished in this iteration
  // The algorithm's scalars, in the order of Algorithm::scalar_names(). Those measuring
  // wall-clock time are named *_fraction or *_s: they are the only ones a seeded run may
  // not repeat exactly.
  std::vector<double> scalars;
};

class Algorithm {
 public:
  virtual ~Algorithm() = default;
  virtual IterationStats train_iteration() = 0;
  // Learning-curve columns the algorithm reports: policy_loss, value_loss, entropy, kl,
  // learning_rate, then any of its own.
  virtual std::vector<std::string> scalar_names() const = 0;
  // The learner's state: parameters, optimizer, RNG states, counters and coefficients.
  // load() is all that `eval --checkpoint` needs, so it must not touch the environments.
  virtual void save(h5::Location group) const = 0;
  virtual void load(h5::Location group) = 0;
  // The sampler's state: every environment mid-episode (save_vec_env_state), recurrent
  // states, anything else sampling carries between iterations. With save() it is what
  // `train --resume` needs to continue bit-for-bit (synchronous algorithms, or
  // train.deterministic). load_sampler() throws UsageError when GROUP does not fit.
  virtual void save_sampler(h5::Location group) const = 0;
  virtual void load_sampler(h5::Location group) = 0;
  // A policy acting with the current weights; argmax unless stochastic.
  virtual std::unique_ptr<Policy> make_policy(bool stochastic) const = 0;
};

struct AlgorithmEntry {
  std::string name;
  std::string description;
  // The section of the algorithm's own keys ("ppo_lstm" for ppo-lstm): every key
  // declare_keys declares is SECTION.key, so tuning one algorithm never changes another.
  std::string key_section;
  std::function<void(config::Schema&)> declare_keys;
  std::function<std::unique_ptr<Algorithm>(const TrainContext&)> make;
  std::string origin;
  // The OS threads beyond its caller's that a run of CONFIG starts when TrainContext::threads
  // is THREADS (at most THREADS - 1); empty: none, all its parallel work is TBB tasks. A
  // sweep takes them off the threads of its shared arena, so that they never oversubscribe.
  std::function<int(const config::Config& config, int threads)> extra_threads;
  // Its training time per agent step relative to ppo's, about: for a sweep to start its
  // longest cells first. The built-ins' are the training times of the paper-quick
  // learning-curve sweep's cells with their current defaults (experiments/speed/sweeps.md, "Sweeps:
  // one arena for every cell"): ppo 23.1 s, ppo-large 25.3 s, ppo-lstm 42.9 s, a2c 7.3 s, appo 7.0
  // s, impala 6.1 s, mappo 26.8 s for 200 k agent steps. Never changes a result.
  double relative_cost = 1.0;
};

}  // namespace uavmarl
