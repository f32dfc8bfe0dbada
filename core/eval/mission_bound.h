// A lower bound on an episode's mission length that no policy can beat, however clairvoyant,
// computed from the tasks the episode created (evaluation only: core/eval/evaluator.h).
//
// The rule. Let task i be created at step c_i (phase 5 or 6 of step c_i, core/env/RULES.md
// section 4), sourced at depot d_i and bound for clinic h_i, at Manhattan distance D_i.
// Its earliest delivery step is e_i = c_i + 1 + D_i, and the mission cannot end before the
// k-th smallest e_i, k = mission.tasks_to_complete:
//   - a task is picked up in the service phase of a step after the one that created it
//     (service, phase 3, runs before that step's restocks and arrivals), by a UAV standing
//     on d_i after that step's move: at step p_i >= c_i + 1;
//   - from d_i a UAV needs D_i moves, one per step, to stand on h_i, and a delivery happens
//     in the service phase after the step's move: at step >= p_i + D_i (the same step when
//     D_i = 0);
//   - a mission succeeds only once k deliveries are done (core/env/RULES.md section 6), each of a
//     different task, so its last step is no earlier than the k-th smallest delivery step,
//     itself no earlier than the k-th smallest e_i over the tasks that exist.
// Its time in seconds: every step lasts at least dt, and the step of the k-th delivery adds
// uav.service_s, so bound_time_s = bound_steps x dt + service_s.
//
// Which tasks: every task the episode created, patient arrivals and restocks alike (a
// restock's delivery counts towards the quota, so leaving restocks out would give no
// bound). Arrivals dropped because 10 tasks were active are not tasks of the episode. The
// restocks depend on the policy (a policy that lets inventories run down raises more); more
// tasks can only lower the bound, so a policy's own restocks never make its ratio to the
// bound look better. Fewer than k tasks created: no mission can succeed, and the bound is
// NaN.
#pragma once

#include <span>
#include <vector>

#include "core/env/env.h"
#include "core/eval/episode_columns.h"

namespace uavmarl {

struct MissionBound {
  double steps = 0.0;   // NaN where fewer than k tasks were created
  double time_s = 0.0;  // NaN likewise
};

// Watches one episode at a time: begin() after reset, observe() after every step.
class MissionBoundTracker {
 public:
  explicit MissionBoundTracker(const EnvConfig& config);
  void begin(const Env& env);
  // Counts the tasks created in the step just taken (and at reset, for begin()).
  void observe(const Env& env);
  // One task created at CREATED_STEP, TRIP_CELLS from its depot to its clinic.
  void add_task(int created_step, int trip_cells);
  void clear();
  MissionBound bound() const;

 private:
  const EnvConfig config_;
  // earliest_[s]: tasks whose earliest delivery step is s; sized once for the longest
  // episode plus the longest trip, so no episode allocates.
  std::vector<int> earliest_;
  int last_id_seen_ = -1;  // tasks get increasing ids: each is counted once
};

// The columns /eval/episodes and /eval/summary add for the bound, each read from an
// episode's metrics and its bound: mission_bound_steps, mission_bound_time_s, and
// mission_over_bound, the mission's steps over mission_bound_steps (successful episodes
// only, NaN otherwise: an episode that did not end its mission has no length to compare).
struct BoundColumn {
  const char* name;
  MetricRange range;
  double (*value)(const EpisodeMetrics& metrics, const MissionBound& bound);
};
std::span<const BoundColumn> mission_bound_columns();

}  // namespace uavmarl
