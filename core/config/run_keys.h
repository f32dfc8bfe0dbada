// Keys of a run rather than of the environment: seed, threads, where results go, progress
// output (run.*), and how a policy is evaluated (eval.*). Declared once here for every
// subcommand; the typed views below are what commands read after parsing.
//
// Keys: run.seed (alias seed), run.threads (threads), run.out (out), run.experiment,
// run.log_every (log-every), run.quiet (quiet), eval.episodes (episodes),
// eval.record (record), eval.policy (policy), eval.stochastic (stochastic).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/config/config.h"
#include "core/config/schema.h"

namespace uavmarl::config {

// Declares the run.* and the eval.* keys (every command that runs episodes has both: train
// ends with an evaluation).
void declare_run_keys(Schema& schema);

struct RunSettings {
  int seed = 0;
  int threads = 0;  // 0: all cores
  std::string out;  // empty: default_output_path()
  std::string experiment = "default";
  double log_every_s = 10.0;
  bool quiet = false;
};

struct EvalSettings {
  std::int64_t episodes = 100;
  std::int64_t record_episodes = 0;  // trajectories kept for the first K episodes
  std::string policy = "greedy";
  bool stochastic = false;
};

RunSettings run_settings_from(const Config& config);
EvalSettings eval_settings_from(const Config& config);

// run.out if set, else results/<experiment>/<algorithm>-n<fleet>-l<arrival>-s<seed>.h5
// (results/README.md), e.g. "results/default/ppo-n8-l0.2-s0.h5". Reads fleet.size and
// tasks.arrival_rate, so the config must hold the environment keys too.
std::string output_path(const Config& config, std::string_view algorithm);

}  // namespace uavmarl::config
