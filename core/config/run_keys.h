// Keys of a run rather than of the environment: seed, threads, where results go, progress
// output (run.*), and how a policy is evaluated (eval.*). Declared once here for every
// subcommand; the typed views below are what commands read after parsing.
//
// Keys: run.seed (alias seed), run.threads (threads), run.out (out), run.experiment,
// run.log_every (log-every), run.quiet (quiet), eval.episodes (episodes),
// eval.record (record), eval.policy (policy), eval.stochastic (stochastic).
#pragma once

#include <array>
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

// The sections of the world's keys (core/env/env_keys.h declares them; a test checks the
// two lists agree): what makes two runs of one policy, fleet, rate and seed play different
// episodes.
inline constexpr std::array<std::string_view, 10> kWorldSections = {
    "clinic", "comm", "fleet", "grid", "mission", "obs", "reward", "scenario", "tasks", "uav"};

bool is_world_key(std::string_view key);

// "-<scenario file stem>" when scenario.file is set, then "-w<8 hex digits>" when any world
// key but fleet.size and tasks.arrival_rate differs from its default: the first 32 bits of an
// FNV-1a hash of those keys and values. Empty at the world's defaults. A function of the
// configuration alone (a --preset and a --config file giving the same values give the same
// name), so runs in different worlds never share a default name.
std::string world_name_suffix(const Config& config);

// run.out if set, else
// results/<experiment>/<algorithm>-n<fleet>-l<arrival>-s<seed><world_name_suffix>.h5
// (results/README.md, cli/README.md), e.g. "results/default/ppo-n8-l0.2-s0.h5" at the
// world's defaults, "results/default/greedy-n8-l0.2-s0-w1a2b3c4d.h5" with
// --preset paper-table. Reads the environment keys, so the config must hold them too.
std::string output_path(const Config& config, std::string_view algorithm);

}  // namespace uavmarl::config
