// What a sweep sweeps: its algorithm list and its axes, read from the sweep.* keys (an
// experiment file's [sweep] section, or --algo, --fleet, --arrival-rate, --seeds,
// --sweep.axis) and the repeatable --axis KEY=V1,V2 options. An --axis on the command line
// replaces a file's axis of the same key and adds the others after the file's axes.
#pragma once

#include <string>
#include <vector>

#include "core/config/config.h"
#include "core/registry.h"
#include "core/sweep/axis.h"

namespace uavmarl::sweep {

// A learning cell trains and then evaluates; a heuristic cell only evaluates.
enum class CellKind { kLearning, kHeuristic };

struct AlgorithmChoice {
  std::string name;
  CellKind kind;
};

struct SweepSpec {
  std::vector<AlgorithmChoice> algorithms;
  Axis fleet;               // fleet.size
  Axis arrival;             // tasks.arrival_rate
  Axis seeds;               // run.seed
  std::vector<Axis> extra;  // every other swept key, in the order given

  size_t cell_count() const;
};

// Throws UsageError for an empty list given explicitly, a bad value, an unknown algorithm
// or key (with close matches), a key swept twice, or an axis over a key the sweep sets
// itself (the sweep.* keys, run.out, run.experiment, train.algo, eval.policy) or that
// says how cells run rather than what they compute (run.threads, run.quiet, run.log_every).
SweepSpec sweep_spec_from(const config::Config& config,
                          const std::vector<std::string>& axis_options, const Registry& registry);

// CONFIG with its sweep.* keys in the canonical form of SPEC, so that two spellings of one
// sweep ("0-2" and "0,1,2") store the same configuration in sweep.h5.
void store_canonical(config::Config& config, const SweepSpec& spec);

}  // namespace uavmarl::sweep
