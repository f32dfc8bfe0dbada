#include "core/env/global_state.h"

#include <algorithm>

namespace uavmarl {

int global_state_size(const EnvConfig& config) {
  return kGlobalUavFloats * config.fleet_size + kGlobalTaskFloats * config.max_active + 1;
}

void write_global_state(const Env& env, int uav, float* out) {
  const EnvConfig& config = env.config();
  const Scenario& scenario = env.scenario();
  const float inv_w = 1.0f / static_cast<float>(scenario.width());
  const float inv_h = 1.0f / static_cast<float>(scenario.height());
  const float inv_standard = 1.0f / static_cast<float>(config.deadline(Urgency::kStandard));
  const int t = env.step_count();

  for (const Uav& u : env.uavs()) {  // the same scales as the observation's own state
    out[0] = static_cast<float>(u.cell.x) * inv_w;
    out[1] = static_cast<float>(u.cell.y) * inv_h;
    out[2] = static_cast<float>(u.payload) / static_cast<float>(config.payload_max);
    out[3] = u.task_id >= 0 ? 1.0f : 0.0f;
    out[4] = static_cast<float>(u.battery_wh / config.battery_wh);
    out += kGlobalUavFloats;
  }

  const Cell at = env.uavs()[uav].cell;
  const std::span<const Task> tasks = env.active_tasks();
  const int shown = std::min(static_cast<int>(tasks.size()), config.max_active);
  for (int k = 0; k < shown; ++k) {
    const Task& task = tasks[k];
    const Cell source = scenario.depot_cell(task.source_depot);
    const Cell target = scenario.clinic_cell(task.target_clinic);
    out[0] = 1.0f;
    out[1] = static_cast<float>(source.x - at.x) * inv_w;
    out[2] = static_cast<float>(source.y - at.y) * inv_h;
    out[3] = static_cast<float>(target.x - at.x) * inv_w;
    out[4] = static_cast<float>(target.y - at.y) * inv_h;
    out[5] = task.urgency == Urgency::kCritical ? 1.0f : 0.0f;
    out[6] = task.urgency == Urgency::kUrgent ? 1.0f : 0.0f;
    out[7] = task.urgency == Urgency::kStandard ? 1.0f : 0.0f;
    out[8] = static_cast<float>(task.deadline_step - t) * inv_standard;
    out[9] = task.holder >= 0 ? 1.0f : 0.0f;
    out += kGlobalTaskFloats;
  }
  std::fill_n(out, kGlobalTaskFloats * (config.max_active - shown), 0.0f);
  out += kGlobalTaskFloats * (config.max_active - shown);

  out[0] = static_cast<float>(t) / static_cast<float>(config.max_steps);
}

}  // namespace uavmarl
