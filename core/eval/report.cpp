#include "core/eval/report.h"

#include <cmath>
#include <cstdio>
#include <utility>

namespace uavmarl {
namespace {

const MetricSummary* find(const std::vector<MetricSummary>& summaries, const std::string& name) {
  for (const auto& s : summaries) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::string format_row(const char* label, const MetricSummary& s, int decimals) {
  char text[160];
  if (s.count == 0) {
    std::snprintf(text, sizeof text, "  %-26s %12s\n", label, "n/a");
  } else if (!std::isfinite(s.ci95_low)) {
    std::snprintf(text, sizeof text, "  %-26s %12.*f\n", label, decimals, s.mean);
  } else {
    std::snprintf(text, sizeof text, "  %-26s %12.*f   [%.*f, %.*f]\n", label, decimals, s.mean,
                  decimals, s.ci95_low, decimals, s.ci95_high);
  }
  return text;
}

}  // namespace

std::string format_eval_table(const std::vector<MetricSummary>& summaries) {
  static const std::pair<const char*, const char*> kRows[] = {
      {"success rate", "success"},
      {"mission time (s)", "mission_time_s"},
      {"on-time rate, critical", "on_time_rate_critical"},
      {"on-time rate, urgent", "on_time_rate_urgent"},
      {"on-time rate, standard", "on_time_rate_standard"},
      {"deaths per episode", "deaths"},
      {"delivered per episode", "delivered"},
      {"episode return", "episode_return"},
      {"mission length / lower bound", "mission_over_bound"},
  };
  std::string table = "  metric                             mean   95% interval\n";
  for (const auto& [label, name] : kRows) {
    if (const MetricSummary* s = find(summaries, name)) {
      table += format_row(label, *s, std::string(name) == "mission_time_s" ? 1 : 3);
    }
  }
  return table;
}

}  // namespace uavmarl
