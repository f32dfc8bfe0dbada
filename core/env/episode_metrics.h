// Per-episode metrics (environment.md section 8). Counters balance:
// tasks_created = delivered + expired + active_at_end (dropped arrivals are apart).
#pragma once

#include <array>
#include <cstdint>

#include "core/env/env_config.h"

namespace uavmarl {

struct EpisodeMetrics {
  uint64_t seed = 0;
  bool success = false;
  bool terminated = false;
  bool truncated = false;
  int steps = 0;
  double mission_time_s = 0.0;
  int tasks_created = 0;
  int tasks_dropped = 0;
  int restocks_created = 0;
  int delivered = 0;
  int delivered_on_time = 0;
  int delivered_late = 0;
  int expired = 0;
  int active_at_end = 0;
  int deaths = 0;
  int on_time_feasible = 0;
  std::array<int, kUrgencyCount> created_by_urgency{};
  std::array<int, kUrgencyCount> on_time_by_urgency{};
  int64_t latency_steps_sum = 0;
  double episode_return = 0.0;  // summed over UAVs and steps (RLlib's convention)
  double distance_km = 0.0;
  double energy_wh = 0.0;
  int conflicts = 0;
  int64_t comm_contacts = 0;

  // Derived rates; NaN where the denominator is zero.
  double on_time_rate() const;
  double on_time_rate(Urgency u) const;
  double mean_latency_steps() const;
  double return_per_uav(int fleet_size) const { return episode_return / fleet_size; }
};

}  // namespace uavmarl
