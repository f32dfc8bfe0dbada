// The observation of one UAV (core/env/RULES.md section 7), written straight into the
// caller's buffer: float32, coordinates divided by the grid size (offsets too, unless
// obs.offsets = steps gives them in cells). Layout:
//   own (5) | others 3 x (N-1) | k pending tasks 9 x k | held task (6) | nearest depot (2) |
//   nearest clinic (2) | global (3) | mission progress (1, with obs.mission_progress) |
//   depot flag (1, with obs.depot_flag)
// What every UAV's observation shares (the pending tasks, the scales) is gathered once
// per call into buffers sized at construction, so nothing here allocates.
#include <algorithm>

#include "core/env/env.h"
#include "core/env/others_block.h"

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
  c.inv_w = 1.0f / static_cast<float>(sim_.scenario->width());
  c.inv_h = 1.0f / static_cast<float>(sim_.scenario->height());
  c.inv_max_steps = 1.0f / static_cast<float>(sim_.config.max_steps);
  c.inv_standard = 1.0f / static_cast<float>(sim_.config.deadline(Urgency::kStandard));
  const bool in_steps = sim_.config.obs_offsets == ObsOffsets::kSteps;
  c.offset_x = in_steps ? 1.0f : c.inv_w;
  c.offset_y = in_steps ? 1.0f : c.inv_h;
  c.pending_count = 0;
  std::fill(c.best_by_depot.begin(), c.best_by_depot.end(), kNoPending);
  std::fill(c.held_index.begin(), c.held_index.end(), -1);
  const int step = sim_.state.step;
  const float inv_standard = c.inv_standard;
  const int active = static_cast<int>(sim_.state.tasks.size());
  for (int index = 0; index < active; ++index) {
    const Task& task = sim_.state.tasks[index];
    if (task.holder >= 0) {
      // The holder's task, found by id as Env::find_task does (a UAV whose task_id names
      // another task falls back to the search below).
      if (task.holder < sim_.fleet_size && sim_.state.uavs[task.holder].task_id == task.id) {
        c.held_index[task.holder] = index;
      }
      continue;
    }
    PendingView& view = c.pending[c.pending_count++];
    view.source = sim_.scenario->depot_cell(task.source_depot);
    view.target = sim_.scenario->clinic_cell(task.target_clinic);
    view.urgency = task.urgency;
    view.remaining = static_cast<float>(task.deadline_step - step) * inv_standard;
    // Ties after distance: urgency, deadline, then index (creation order, as the id).
    view.tie_key = (static_cast<uint64_t>(task.urgency) << 40) |
                   (static_cast<uint64_t>(task.deadline_step) << 16) |
                   static_cast<uint64_t>(c.pending_count - 1);
    uint64_t& best = c.best_by_depot[task.source_depot];
    best = std::min(best, view.tie_key);
  }
  c.pending_depots = 0;
  for (int d = 0; d < static_cast<int>(c.best_by_depot.size()); ++d) {
    if (c.best_by_depot[d] == kNoPending) continue;
    c.pending_depot_cells[c.pending_depots] = sim_.scenario->depot_cell(d);
    c.pending_depot_keys[c.pending_depots] = c.best_by_depot[d];
    ++c.pending_depots;
  }
  c.active_fraction = static_cast<float>(active) / static_cast<float>(sim_.config.max_active);
  c.pending_fraction =
      active > 0 ? static_cast<float>(c.pending_count) / static_cast<float>(active) : 0.0f;
  const int held = active - c.pending_count;
  c.mission_progress = static_cast<float>(sim_.state.metrics.delivered + held) /
                       static_cast<float>(sim_.config.tasks_to_complete);
}

void Env::write_observations(std::span<float> out) const {
  if (phase_timer_) phase_timer_->start();
  gather_observation_context();
  for (int i = 0; i < sim_.fleet_size; ++i)
    write_observation_in_context(i, out.data() + i * obs_size_);
  lap(StepPhase::kObservations);
}

void Env::write_observation(int i, float* out) const {
  gather_observation_context();
  write_observation_in_context(i, out);
}

void Env::write_observation_in_context(int i, float* out) const {
  const ObservationContext& c = obs_context_;
  // Locals, not the context's fields: the stores through `out` (floats) could alias those,
  // and the compiler would reload them after every store.
  const float inv_w = c.inv_w, inv_h = c.inv_h;
  const float offset_x = c.offset_x, offset_y = c.offset_y;
  const float inv_max_steps = c.inv_max_steps, inv_standard = c.inv_standard;
  const int step = sim_.state.step;
  const int n = sim_.fleet_size;
  const Uav& self = sim_.state.uavs[i];
  const Cell at = self.cell;
  auto put_offset = [at, offset_x, offset_y](Cell to, float* slot) {
    slot[0] = static_cast<float>(to.x - at.x) * offset_x;
    slot[1] = static_cast<float>(to.y - at.y) * offset_y;
  };

  // 1. Own state.
  out[0] = static_cast<float>(at.x) * inv_w;
  out[1] = static_cast<float>(at.y) * inv_h;
  out[2] = static_cast<float>(self.payload) / static_cast<float>(sim_.config.payload_max);
  out[3] = self.task_id >= 0 ? 1.0f : 0.0f;
  out[4] = static_cast<float>(self.battery_wh / sim_.config.battery_wh);
  out += 5;

  // 2. Others, by last-known distance, then id.
  const Sighting* seen = &sim_.state.known[static_cast<size_t>(i) * n];
  auto put_other = [&](int j, float* slot) {
    put_offset(seen[j].cell, slot);
    slot[2] = static_cast<float>(step - seen[j].step) * inv_max_steps;
  };
  const int others = n - 1;
  if (n <= others_block::kOthersLanes && rank_keys_fit_) {
    // Every float after the block is written below, so the vector stores may spill there.
    const int readable = (n - i) * n;
    const int out_room = obs_size_ - 5;
    others_block::write_others_vectorised(seen, readable, n, i, at, step, offset_x, offset_y,
                                          inv_max_steps, out, out_room);
  } else if (n <= kRankSortMax && rank_keys_fit_) {
    // Keys (squared distance, then id) are unique; each UAV lands at its rank among them,
    // counted branch-free over a padded block so that the compiler vectorises it. The UAV
    // itself takes the largest key, so it ranks last, at the slot just past the others,
    // which the next block overwrites: no skip in the loops.
    uint32_t* keys = rank_keys_.data();
    int32_t* ranks = ranks_.data();
    const int padded = (n + 7) & ~7;
    for (int j = 0; j < n; ++j) {
      const int dx = seen[j].cell.x - at.x;
      const int dy = seen[j].cell.y - at.y;
      keys[j] =
          (static_cast<uint32_t>(dx * dx + dy * dy) << kRankIdBits) | static_cast<uint32_t>(j);
    }
    keys[i] = ~uint32_t{0};
    for (int k = n; k < padded; ++k) keys[k] = ~uint32_t{0};
    if (padded <= 8) {
      rank_keys<8>(keys, n, ranks);
    } else if (padded <= 16) {
      rank_keys<16>(keys, n, ranks);
    } else {
      rank_keys<kRankSortMax>(keys, n, ranks);
    }
    for (int j = 0; j < n; ++j) put_other(j, out + 3 * ranks[j]);
  } else {
    uint64_t* keys = sort_keys_.data();
    int k = 0;
    for (int j = 0; j < n; ++j) {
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
  const int shown = std::min(c.pending_count, sim_.config.obs_pending_tasks);
  auto put_pending = [&](const PendingView& task, float* slot) {
    slot[0] = 1.0f;
    put_offset(task.source, slot + 1);
    put_offset(task.target, slot + 3);
    write_urgency(task.urgency, slot + 5);
    slot[8] = task.remaining;
  };
  if (shown == 1) {
    // The default: the best of the depots' best tasks, no pass over every task.
    uint64_t best = kNoPending;
    for (int d = 0; d < c.pending_depots; ++d) {
      const auto distance = static_cast<uint64_t>(manhattan(at, c.pending_depot_cells[d]));
      best = std::min(best, (distance << 44) | c.pending_depot_keys[d]);
    }
    put_pending(c.pending[best & 0xFFFF], out);
  } else if (shown > 1) {
    uint64_t* keys = sort_keys_.data();
    for (int p = 0; p < c.pending_count; ++p) {
      const auto distance = static_cast<uint64_t>(manhattan(at, c.pending[p].source));
      keys[p] = (distance << 44) | c.pending[p].tie_key;
    }
    std::sort(keys, keys + c.pending_count);
    for (int k = 0; k < shown; ++k) put_pending(c.pending[keys[k] & 0xFFFF], out + 9 * k);
  }
  out += 9 * shown;
  const int missing = (sim_.config.obs_pending_tasks - shown) * 9;
  std::fill(out, out + missing, 0.0f);
  out += missing;

  // 4. Held task.
  const Task* held = nullptr;
  if (self.task_id >= 0) {
    held = c.held_index[i] >= 0 ? &sim_.state.tasks[c.held_index[i]] : find_task(self.task_id);
  }
  if (held != nullptr) {
    put_offset(sim_.scenario->clinic_cell(held->target_clinic), out);
    out[2] = static_cast<float>(held->deadline_step - step) * inv_standard;  // < 0 when late
    write_urgency(held->urgency, out + 3);
  } else {
    std::fill(out, out + 6, 0.0f);
  }
  out += 6;

  // 5-6. Nearest depot and clinic.
  const int nearest_depot = sim_.scenario->nearest_depot(at);
  put_offset(sim_.scenario->depot_cell(nearest_depot), out);
  put_offset(sim_.scenario->clinic_cell(sim_.scenario->nearest_clinic(at)), out + 2);
  out += 4;

  // 7. Global.
  out[0] = c.active_fraction;
  out[1] = c.pending_fraction;
  out[2] = static_cast<float>(step) * inv_max_steps;
  out += 3;
  if (sim_.config.obs_mission_progress) *out++ = c.mission_progress;
  if (sim_.config.obs_depot_flag)
    *out++ = c.best_by_depot[nearest_depot] != kNoPending ? 1.0f : 0.0f;
}

}  // namespace uavmarl
