// /eval (results/README.md): a row per evaluation episode, the summary statistics as
// attributes, and the recorded trajectories.
#pragma once

#include <string>

#include "core/eval/evaluator.h"
#include "core/io/file.h"

namespace uavmarl {

struct EvalDescription {
  std::string policy;      // algorithm or heuristic name
  std::string checkpoint;  // empty for heuristics
  bool stochastic = false;
  int fleet_size = 0;
};

void write_eval(h5::File& file, const EvaluationResult& result, const EvalDescription& what);

}  // namespace uavmarl
