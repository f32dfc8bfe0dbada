// The short table `uavmarl eval` prints: success rate, mission time, on-time rate per
// urgency class, deaths and return, each with its 95% interval.
#pragma once

#include <string>
#include <vector>

#include "core/eval/summary.h"

namespace uavmarl {

std::string format_eval_table(const std::vector<MetricSummary>& summaries);

}  // namespace uavmarl
