#include "core/eval/episode_columns.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace uavmarl {
namespace {

using M = const EpisodeMetrics&;
constexpr int kCritical = static_cast<int>(Urgency::kCritical);
constexpr int kUrgent = static_cast<int>(Urgency::kUrgent);
constexpr int kStandard = static_cast<int>(Urgency::kStandard);

template <int kRow>
double reward_row(M m, int) {
  return m.reward_by_row[kRow];
}

template <int... kRows>
void add_reward_rows(std::vector<MetricColumn>& columns, std::integer_sequence<int, kRows...>) {
  static const std::array<std::string, kRewardRowCount> names = [] {
    std::array<std::string, kRewardRowCount> n;
    for (int r = 0; r < kRewardRowCount; ++r) n[r] = "reward_" + std::string(kRewardRowNames[r]);
    return n;
  }();
  (columns.push_back(MetricColumn{names[kRows].c_str(), MetricKind::kReal, &reward_row<kRows>}),
   ...);
}

const std::array kFixedColumns = {
    MetricColumn{"success", MetricKind::kFlag, [](M m, int) { return double(m.success); }},
    MetricColumn{"terminated", MetricKind::kFlag, [](M m, int) { return double(m.terminated); }},
    MetricColumn{"truncated", MetricKind::kFlag, [](M m, int) { return double(m.truncated); }},
    MetricColumn{"steps", MetricKind::kCount, [](M m, int) { return double(m.steps); }},
    MetricColumn{"mission_time_s", MetricKind::kReal, [](M m, int) { return m.mission_time_s; },
                 MetricRange::kNonNegative},
    MetricColumn{"tasks_created", MetricKind::kCount,
                 [](M m, int) { return double(m.tasks_created); }},
    MetricColumn{"tasks_dropped", MetricKind::kCount,
                 [](M m, int) { return double(m.tasks_dropped); }},
    MetricColumn{"restocks_created", MetricKind::kCount,
                 [](M m, int) { return double(m.restocks_created); }},
    MetricColumn{"delivered", MetricKind::kCount, [](M m, int) { return double(m.delivered); }},
    MetricColumn{"delivered_on_time", MetricKind::kCount,
                 [](M m, int) { return double(m.delivered_on_time); }},
    MetricColumn{"delivered_late", MetricKind::kCount,
                 [](M m, int) { return double(m.delivered_late); }},
    MetricColumn{"expired", MetricKind::kCount, [](M m, int) { return double(m.expired); }},
    MetricColumn{"active_at_end", MetricKind::kCount,
                 [](M m, int) { return double(m.active_at_end); }},
    MetricColumn{"deaths", MetricKind::kCount, [](M m, int) { return double(m.deaths); }},
    MetricColumn{"on_time_feasible", MetricKind::kCount,
                 [](M m, int) { return double(m.on_time_feasible); }},
    MetricColumn{"created_critical", MetricKind::kCount,
                 [](M m, int) { return double(m.created_by_urgency[kCritical]); }},
    MetricColumn{"created_urgent", MetricKind::kCount,
                 [](M m, int) { return double(m.created_by_urgency[kUrgent]); }},
    MetricColumn{"created_standard", MetricKind::kCount,
                 [](M m, int) { return double(m.created_by_urgency[kStandard]); }},
    MetricColumn{"on_time_rate", MetricKind::kReal, [](M m, int) { return m.on_time_rate(); },
                 MetricRange::kUnitInterval},
    MetricColumn{"on_time_rate_critical", MetricKind::kReal,
                 [](M m, int) { return m.on_time_rate(Urgency::kCritical); },
                 MetricRange::kUnitInterval},
    MetricColumn{"on_time_rate_urgent", MetricKind::kReal,
                 [](M m, int) { return m.on_time_rate(Urgency::kUrgent); },
                 MetricRange::kUnitInterval},
    MetricColumn{"on_time_rate_standard", MetricKind::kReal,
                 [](M m, int) { return m.on_time_rate(Urgency::kStandard); },
                 MetricRange::kUnitInterval},
    MetricColumn{"mean_latency_steps", MetricKind::kReal,
                 [](M m, int) { return m.mean_latency_steps(); }, MetricRange::kNonNegative},
    MetricColumn{"episode_return", MetricKind::kReal, [](M m, int) { return m.episode_return; }},
    MetricColumn{"return_per_uav", MetricKind::kReal,
                 [](M m, int n) { return m.return_per_uav(n); }},
    MetricColumn{"distance_km", MetricKind::kReal, [](M m, int) { return m.distance_km; },
                 MetricRange::kNonNegative},
    MetricColumn{"energy_wh", MetricKind::kReal, [](M m, int) { return m.energy_wh; },
                 MetricRange::kNonNegative},
    MetricColumn{"conflicts", MetricKind::kCount, [](M m, int) { return double(m.conflicts); }},
    MetricColumn{"comm_contacts", MetricKind::kCount,
                 [](M m, int) { return double(m.comm_contacts); }},
    MetricColumn{"pickups", MetricKind::kCount, [](M m, int) { return double(m.pickups); }},
    MetricColumn{"refills", MetricKind::kCount, [](M m, int) { return double(m.refills); }},
    MetricColumn{"holding_steps", MetricKind::kCount,
                 [](M m, int) { return double(m.holding_steps); }},
    MetricColumn{"idle_steps", MetricKind::kCount, [](M m, int) { return double(m.idle_steps); }},
    MetricColumn{"undo_moves", MetricKind::kCount, [](M m, int) { return double(m.undo_moves); }},
    MetricColumn{"delivered_per_uav_min", MetricKind::kCount,
                 [](M m, int) { return double(m.delivered_per_uav_min); }},
    MetricColumn{"delivered_per_uav_max", MetricKind::kCount,
                 [](M m, int) { return double(m.delivered_per_uav_max); }},
};

std::vector<MetricColumn> make_columns() {
  std::vector<MetricColumn> columns(kFixedColumns.begin(), kFixedColumns.end());
  add_reward_rows(columns, std::make_integer_sequence<int, kRewardRowCount>{});
  return columns;
}

}  // namespace

MetricRange metric_range(const MetricColumn& column) {
  switch (column.kind) {
    case MetricKind::kFlag:
      return MetricRange::kZeroOrOne;
    case MetricKind::kCount:
      return MetricRange::kNonNegative;
    case MetricKind::kReal:
      break;
  }
  return column.real_range;
}

std::span<const MetricColumn> episode_metric_columns() {
  static const std::vector<MetricColumn> columns = make_columns();
  return columns;
}

}  // namespace uavmarl
