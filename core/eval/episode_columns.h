// The per-episode metrics as named columns (core/env/RULES.md section 8), declared once:
// the /eval/episodes table, the /eval/summary attributes and the printed table all
// read this list, so a metric added here appears everywhere.
#pragma once

#include <span>

#include "core/env/episode_metrics.h"

namespace uavmarl {

enum class MetricKind { kFlag, kCount, kReal };

// The values a metric can take, which decide its interval (core/eval/summary.h): 0 or 1
// (a flag per episode), a fraction in [0, 1], never negative, or any.
enum class MetricRange { kZeroOrOne, kUnitInterval, kNonNegative, kAny };

struct MetricColumn {
  const char* name;  // snake_case, unit in the name
  MetricKind kind;
  double (*value)(const EpisodeMetrics& metrics, int fleet_size);
  // For kReal columns; a flag is always in [0, 1] and a count never negative.
  MetricRange real_range = MetricRange::kAny;
};

// The range of COLUMN's values.
MetricRange metric_range(const MetricColumn& column);

// Every metric except the episode index and its seed (written as their own columns).
std::span<const MetricColumn> episode_metric_columns();

}  // namespace uavmarl
