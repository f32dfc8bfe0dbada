// The observation of one UAV (core/env/RULES.md section 7), written straight into the
// caller's buffer: float32, coordinates divided by the grid size. Layout:
//   own (5) | others 3 x (N-1) | k pending tasks 9 x k | held task (6) | nearest depot (2) |
//   nearest clinic (2) | global (3) | mission progress (1, with obs.mission_progress) |
//   depot flag (1, with obs.depot_flag)
// What every UAV's observation shares (the pending tasks, the scales) is gathered once
// per call into buffers sized at construction, so nothing here allocates.
#include <algorithm>

#include "core/env/env.h"

namespace uavmarl {
namespace {

constexpr int kRankSortMax = 32;  // above this many others, sort instead of ranking

// ranks[a] = how many of the first `count` keys are below keys[a]. A compile-time width
// keeps the counters in vector registers (keys beyond `count` are padding).
template <int kLanes>
void rank_keys(const uint32_t* keys, int count, int32_t* ranks) {
  int32_t lane_ranks[kLanes] = {};
  for (int b = 0; b < count; ++b) {
    const uint32_t key_b = keys[b];
    for (int a = 0; a < kLanes; ++a) lane_ranks[a] += keys[a] > key_b ? 1 : 0;
  }
  std::copy(lane_ranks, lane_ranks + kLanes, ranks);
}

void write_urgency(Urgency u, float* out) {
  out[0] = u == Urgency::kCritical ? 1.0f : 0.0f;
  out[1] = u == Urgency::kUrgent ? 1.0f : 0.0f;
  out[2] = u == Urgency::kStandard ? 1.0f : 0.0f;
}

}  // namespace

void Env::gather_observation_context() const {
  ObservationContext& c = obs_context_;
  c.inv_w = 1.0f / static_cast<float>(scenario_->width());
  c.inv_h = 1.0f / static_cast<float>(scenario_->height());
  c.inv_max_steps = 1.0f / static_cast<float>(config_.max_steps);
  c.inv_standard = 1.0f / static_cast<float>(config_.deadline(Urgency::kStandard));
  const bool in_steps = config_.obs_offsets == ObsOffsets::kSteps;
  c.offset_x = in_steps ? 1.0f : c.inv_w;
  c.offset_y = in_steps ? 1.0f : c.inv_h;
  c.pending_count = 0;
  if (config_.obs_depot_flag) std::fill(c.depot_has_pending.begin(), c.depot_has_pending.end(), 0);
  for (int index = 0; index < static_cast<int>(state_.tasks.size()); ++index) {
    const Task& task = state_.tasks[index];
    if (task.holder >= 0) continue;
    if (config_.obs_depot_flag) c.depot_has_pending[task.source_depot] = 1;
    PendingView& view = c.pending[c.pending_count++];
    view.source = scenario_->depot_cell(task.source_depot);
    view.target = scenario_->clinic_cell(task.target_clinic);
    view.urgency = task.urgency;
    view.remaining = static_cast<float>(task.deadline_step - state_.step) * c.inv_standard;
    // Ties after distance: urgency, deadline, then index (creation order, as the id).
    view.tie_key = (static_cast<uint64_t>(task.urgency) << 40) |
                   (static_cast<uint64_t>(task.deadline_step) << 16) |
                   static_cast<uint64_t>(c.pending_count - 1);
  }
  const int active = static_cast<int>(state_.tasks.size());
  c.active_fraction = static_cast<float>(active) / static_cast<float>(config_.max_active);
  c.pending_fraction =
      active > 0 ? static_cast<float>(c.pending_count) / static_cast<float>(active) : 0.0f;
  const int held = active - c.pending_count;
  c.mission_progress = static_cast<float>(state_.metrics.delivered + held) /
                       static_cast<float>(config_.tasks_to_complete);
}

void Env::write_observations(std::span<float> out) const {
  if (phase_timer_) phase_timer_->start();
  gather_observation_context();
  for (int i = 0; i < fleet_size_; ++i) write_observation_in_context(i, out.data() + i * obs_size_);
  lap(StepPhase::kObservations);
}

void Env::write_observation(int i, float* out) const {
  gather_observation_context();
  write_observation_in_context(i, out);
}

void Env::write_observation_in_context(int i, float* out) const {
  const ObservationContext& c = obs_context_;
  const Uav& self = state_.uavs[i];
  const Cell at = self.cell;
  auto put_offset = [&](Cell to, float* slot) {
    slot[0] = static_cast<float>(to.x - at.x) * c.offset_x;
    slot[1] = static_cast<float>(to.y - at.y) * c.offset_y;
  };

  // 1. Own state.
  out[0] = static_cast<float>(at.x) * c.inv_w;
  out[1] = static_cast<float>(at.y) * c.inv_h;
  out[2] = static_cast<float>(self.payload) / static_cast<float>(config_.payload_max);
  out[3] = self.task_id >= 0 ? 1.0f : 0.0f;
  out[4] = static_cast<float>(self.battery_wh / config_.battery_wh);
  out += 5;

  // 2. Others, by last-known distance, then id. Each lands at its rank among the keys
  // (unique: the id is in the low bits), counted without branches; a large fleet sorts,
  // since counting is quadratic.
  const Sighting* seen = &state_.known[i * fleet_size_];
  auto put_other = [&](int j, float* slot) {
    put_offset(seen[j].cell, slot);
    slot[2] = static_cast<float>(state_.step - seen[j].step) * c.inv_max_steps;
  };
  const int others = fleet_size_ - 1;
  if (others <= kRankSortMax && rank_keys_fit_) {
    // Keys (squared distance, then id) are unique; each UAV lands at its rank, counted
    // branch-free over a padded block so the compiler vectorises it.
    uint32_t* keys = rank_keys_.data();
    int32_t* ranks = ranks_.data();
    const int padded = (others + 7) & ~7;
    int k = 0;
    for (int j = 0; j < fleet_size_; ++j) {
      if (j == i) continue;
      const int dx = seen[j].cell.x - at.x;
      const int dy = seen[j].cell.y - at.y;
      keys[k++] =
          (static_cast<uint32_t>(dx * dx + dy * dy) << kRankIdBits) | static_cast<uint32_t>(j);
    }
    for (; k < padded; ++k) keys[k] = ~uint32_t{0};
    if (padded <= 8) {
      rank_keys<8>(keys, others, ranks);
    } else if (padded <= 16) {
      rank_keys<16>(keys, others, ranks);
    } else {
      rank_keys<kRankSortMax>(keys, others, ranks);
    }
    for (int a = 0; a < others; ++a) put_other(keys[a] & kRankIdMask, out + 3 * ranks[a]);
  } else {
    uint64_t* keys = sort_keys_.data();
    int k = 0;
    for (int j = 0; j < fleet_size_; ++j) {
      if (j == i) continue;
      const int64_t dx = seen[j].cell.x - at.x;
      const int64_t dy = seen[j].cell.y - at.y;
      keys[k++] = (static_cast<uint64_t>(dx * dx + dy * dy) << 20) | static_cast<uint64_t>(j);
    }
    std::sort(keys, keys + others);
    for (int a = 0; a < others; ++a) put_other(static_cast<int>(keys[a] & 0xFFFFF), out + 3 * a);
  }
  out += 3 * others;

  // 3. The k nearest pending tasks: Manhattan to the source, then the tie key.
  uint64_t* keys = sort_keys_.data();
  for (int p = 0; p < c.pending_count; ++p) {
    const auto distance = static_cast<uint64_t>(manhattan(at, c.pending[p].source));
    keys[p] = (distance << 44) | c.pending[p].tie_key;
  }
  const int shown = std::min(c.pending_count, config_.obs_pending_tasks);
  if (shown == 1) {  // the default: one minimum, no sort
    std::iter_swap(keys, std::min_element(keys, keys + c.pending_count));
  } else {
    std::sort(keys, keys + c.pending_count);
  }
  for (int k = 0; k < shown; ++k) {
    const PendingView& task = c.pending[keys[k] & 0xFFFF];
    out[0] = 1.0f;
    put_offset(task.source, out + 1);
    put_offset(task.target, out + 3);
    write_urgency(task.urgency, out + 5);
    out[8] = task.remaining;
    out += 9;
  }
  const int missing = (config_.obs_pending_tasks - shown) * 9;
  std::fill(out, out + missing, 0.0f);
  out += missing;

  // 4. Held task.
  if (const Task* task = self.task_id >= 0 ? find_task(self.task_id) : nullptr) {
    put_offset(scenario_->clinic_cell(task->target_clinic), out);
    out[2] =
        static_cast<float>(task->deadline_step - state_.step) * c.inv_standard;  // < 0 when late
    write_urgency(task->urgency, out + 3);
  } else {
    std::fill(out, out + 6, 0.0f);
  }
  out += 6;

  // 5-6. Nearest depot and clinic.
  const int nearest_depot = scenario_->nearest_depot(at);
  put_offset(scenario_->depot_cell(nearest_depot), out);
  put_offset(scenario_->clinic_cell(scenario_->nearest_clinic(at)), out + 2);
  out += 4;

  // 7. Global.
  out[0] = c.active_fraction;
  out[1] = c.pending_fraction;
  out[2] = static_cast<float>(state_.step) * c.inv_max_steps;
  out += 3;
  if (config_.obs_mission_progress) *out++ = c.mission_progress;
  if (config_.obs_depot_flag) *out++ = c.depot_has_pending[nearest_depot] ? 1.0f : 0.0f;
}

}  // namespace uavmarl
