// Per-episode metrics (core/env/RULES.md section 8), the return split by reward row, and
// behaviour counters. Counters balance:
// tasks_created = delivered + expired + active_at_end (dropped arrivals are apart).
//
// for_each_metric_field lists every stored field once, with its name: the checkpoint codec
// (vec_env_state.cpp) is driven by it, so a field listed there is saved and restored with
// no other list to keep in step (a static_assert on the struct's size there catches a
// field added here but not listed).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "core/env/env_config.h"
#include "core/env/reward_rows.h"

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

  // The return split by reward row (reward_rows.h), summed over UAVs and steps.
  std::array<double, kRewardRowCount> reward_by_row{};

  // Behaviour, summed over UAVs and steps.
  int pickups = 0;
  int refills = 0;
  int64_t holding_steps = 0;  // UAV-steps ending with a task held
  int64_t idle_steps = 0;     // UAV-steps whose effective action was a stay
  int64_t undo_moves = 0;     // moves opposite to the same UAV's move of the step before
  // Deliveries of the UAV that delivered least and most; set when the episode ends.
  int delivered_per_uav_min = 0;
  int delivered_per_uav_max = 0;

  // Derived rates; NaN where the denominator is zero.
  double on_time_rate() const;
  double on_time_rate(Urgency u) const;
  double mean_latency_steps() const;
  double return_per_uav(int fleet_size) const { return episode_return / fleet_size; }
};

// Calls visit(name, field) for every field but the seed, in a fixed order; M is
// EpisodeMetrics or const EpisodeMetrics. Fields are int, int64_t, bool or double.
template <typename M, typename Visit>
void for_each_metric_field(M& m, Visit&& visit) {
  visit("steps", m.steps);
  visit("tasks_created", m.tasks_created);
  visit("tasks_dropped", m.tasks_dropped);
  visit("restocks_created", m.restocks_created);
  visit("delivered", m.delivered);
  visit("delivered_on_time", m.delivered_on_time);
  visit("delivered_late", m.delivered_late);
  visit("expired", m.expired);
  visit("active_at_end", m.active_at_end);
  visit("deaths", m.deaths);
  visit("on_time_feasible", m.on_time_feasible);
  visit("created_critical", m.created_by_urgency[0]);
  visit("created_urgent", m.created_by_urgency[1]);
  visit("created_standard", m.created_by_urgency[2]);
  visit("on_time_critical", m.on_time_by_urgency[0]);
  visit("on_time_urgent", m.on_time_by_urgency[1]);
  visit("on_time_standard", m.on_time_by_urgency[2]);
  visit("latency_steps_sum", m.latency_steps_sum);
  visit("conflicts", m.conflicts);
  visit("comm_contacts", m.comm_contacts);
  visit("success", m.success);
  visit("terminated", m.terminated);
  visit("truncated", m.truncated);
  visit("pickups", m.pickups);
  visit("refills", m.refills);
  visit("holding_steps", m.holding_steps);
  visit("idle_steps", m.idle_steps);
  visit("undo_moves", m.undo_moves);
  visit("delivered_per_uav_min", m.delivered_per_uav_min);
  visit("delivered_per_uav_max", m.delivered_per_uav_max);
  visit("mission_time_s", m.mission_time_s);
  visit("episode_return", m.episode_return);
  visit("distance_km", m.distance_km);
  visit("energy_wh", m.energy_wh);
  for (int row = 0; row < kRewardRowCount; ++row) {
    visit(std::string("reward_") + std::string(kRewardRowNames[row]), m.reward_by_row[row]);
  }
}

}  // namespace uavmarl
