// The per-episode metrics as named columns (core/env/RULES.md section 8), declared once:
// the /eval/episodes table, the /eval/summary attributes and the printed table all
// read this list, so a metric added here appears everywhere.
#pragma once

#include <span>

#include "core/env/episode_metrics.h"

namespace uavmarl {

enum class MetricKind { kFlag, kCount, kReal };

struct MetricColumn {
  const char* name;  // snake_case, unit in the name
  MetricKind kind;
  double (*value)(const EpisodeMetrics& metrics, int fleet_size);
};

// Every metric except the episode index and its seed (written as their own columns).
std::span<const MetricColumn> episode_metric_columns();

}  // namespace uavmarl
