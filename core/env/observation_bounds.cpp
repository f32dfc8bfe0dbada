#include "core/env/observation_bounds.h"

#include <algorithm>
#include <utility>

namespace uavmarl {
namespace {

// The scales of observation.cpp and global_state.cpp, computed the same way.
struct Scales {
  float inv_w, inv_h, inv_max_steps, inv_standard;
  int min_deadline, max_deadline;
  explicit Scales(const EnvConfig& config)
      : inv_w(1.0f / static_cast<float>(config.grid_width)),
        inv_h(1.0f / static_cast<float>(config.grid_height)),
        inv_max_steps(1.0f / static_cast<float>(config.max_steps)),
        inv_standard(1.0f / static_cast<float>(config.deadline(Urgency::kStandard))),
        min_deadline(*std::min_element(config.deadline_steps.begin(), config.deadline_steps.end())),
        max_deadline(
            *std::max_element(config.deadline_steps.begin(), config.deadline_steps.end())) {}
};

class Builder {
 public:
  // COUNT floats within [low, high], widened to hold 0.
  void add(int count, float low, float high) {
    bounds_.low.insert(bounds_.low.end(), count, std::min(low, 0.0f));
    bounds_.high.insert(bounds_.high.end(), count, std::max(high, 0.0f));
  }
  void unit(int count) { add(count, 0.0f, 1.0f); }
  // dx, dy: an offset between two cells of the grid, times SCALE_X and SCALE_Y.
  void offset(const EnvConfig& config, float scale_x, float scale_y) {
    const float x = static_cast<float>(config.grid_width - 1) * scale_x;
    const float y = static_cast<float>(config.grid_height - 1) * scale_y;
    add(1, -x, x);
    add(1, -y, y);
  }
  FloatBounds take() { return std::move(bounds_); }

 private:
  FloatBounds bounds_;
};

}  // namespace

FloatBounds observation_bounds(const EnvConfig& config) {
  const Scales s(config);
  const bool in_steps = config.obs_offsets == ObsOffsets::kSteps;
  const float offset_x = in_steps ? 1.0f : s.inv_w;
  const float offset_y = in_steps ? 1.0f : s.inv_h;
  const float pending_remaining = static_cast<float>(s.max_deadline) * s.inv_standard;
  const float held_remaining_low =
      static_cast<float>(s.min_deadline - config.max_steps) * s.inv_standard;
  const float age_high = static_cast<float>(config.max_steps) * s.inv_max_steps;
  Builder b;
  // 1. own: x, y, payload fraction, holds-task flag, battery fraction.
  b.add(1, 0.0f, static_cast<float>(config.grid_width - 1) * s.inv_w);
  b.add(1, 0.0f, static_cast<float>(config.grid_height - 1) * s.inv_h);
  b.unit(3);
  // 2. others: dx, dy, age.
  for (int j = 0; j < config.fleet_size - 1; ++j) {
    b.offset(config, offset_x, offset_y);
    b.add(1, 0.0f, age_high);
  }
  // 3. pending tasks: exists, source dx, dy, target dx, dy, urgency one-hot, remaining.
  for (int k = 0; k < config.obs_pending_tasks; ++k) {
    b.unit(1);
    b.offset(config, offset_x, offset_y);
    b.offset(config, offset_x, offset_y);
    b.unit(3);
    b.add(1, 0.0f, pending_remaining);
  }
  // 4. held task: target dx, dy, remaining (negative when late), urgency one-hot.
  b.offset(config, offset_x, offset_y);
  b.add(1, held_remaining_low, pending_remaining);
  b.unit(3);
  // 5-6. nearest depot and clinic.
  b.offset(config, offset_x, offset_y);
  b.offset(config, offset_x, offset_y);
  // 7. global: active fraction, pending fraction, t / max_steps.
  b.unit(2);
  b.add(1, 0.0f, age_high);
  if (config.obs_mission_progress) {
    // Each UAV picks up at most once a step; with the wind-down none does once the quota
    // is delivered, when at most N - 1 others hold a task.
    const int most = config.wind_down ? config.tasks_to_complete - 1 + config.fleet_size
                                      : config.fleet_size * config.max_steps;
    b.add(1, 0.0f, static_cast<float>(most) / static_cast<float>(config.tasks_to_complete));
  }
  if (config.obs_depot_flag) b.unit(1);
  return b.take();
}

FloatBounds global_state_bounds(const EnvConfig& config) {
  const Scales s(config);
  const float remaining_low =
      static_cast<float>(s.min_deadline - config.max_steps) * s.inv_standard;
  const float remaining_high = static_cast<float>(s.max_deadline) * s.inv_standard;
  Builder b;
  for (int i = 0; i < config.fleet_size; ++i) {
    b.add(1, 0.0f, static_cast<float>(config.grid_width - 1) * s.inv_w);
    b.add(1, 0.0f, static_cast<float>(config.grid_height - 1) * s.inv_h);
    b.unit(3);
  }
  for (int k = 0; k < config.max_active; ++k) {
    b.unit(1);
    b.offset(config, s.inv_w, s.inv_h);
    b.offset(config, s.inv_w, s.inv_h);
    b.unit(3);
    b.add(1, remaining_low, remaining_high);  // held tasks may be late
    b.unit(1);
  }
  b.unit(1);  // t / max_steps, a float division
  return b.take();
}

}  // namespace uavmarl
