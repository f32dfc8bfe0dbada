#include "core/env/observation_layout.h"

namespace uavmarl {

std::vector<ObservationBlock> observation_blocks(const EnvConfig& config) {
  const int others = config.fleet_size - 1;
  const int pending = config.obs_pending_tasks;
  std::vector<ObservationBlock> blocks = {
      {"own", 5, "(x, y, payload/payload_max, holds_task, battery/capacity)"},
      {"others", 3 * others,
       std::to_string(others) +
           " x (dx, dy, age/max_steps) of the last-known cells, nearest first, ties by id"},
      {"pending", 9 * pending,
       std::to_string(pending) +
           " x (present, source dx, dy, target dx, dy, critical, urgent, standard, "
           "remaining/standard deadline), nearest source first, zeros when absent"},
      {"held", 6,
       "(target dx, dy, remaining/standard deadline, critical, urgent, standard), zeros when "
       "none"},
      {"nearest_depot", 2, "(dx, dy)"},
      {"nearest_clinic", 2, "(dx, dy)"},
      {"global", 3, "(active/max_active, pending/active, step/max_steps)"},
  };
  if (config.obs_mission_progress) {
    blocks.push_back({"mission_progress", 1, "((delivered + held)/tasks_to_complete)"});
  }
  if (config.obs_depot_flag) {
    blocks.push_back({"depot_flag", 1, "(1 if a pending task waits at the nearest depot)"});
  }
  return blocks;
}

std::string observation_layout(const EnvConfig& config) {
  int at = 0;
  std::string text;
  for (const ObservationBlock& block : observation_blocks(config)) {
    if (!text.empty()) text += "; ";
    text += block.name + " " + std::to_string(at) + ":" + std::to_string(at + block.size) + " " +
            block.fields;
    at += block.size;
  }
  if (config.obs_offsets == ObsOffsets::kSteps) {
    return text + "; x by grid width, y by grid height; dx, dy in cells";
  }
  return text + "; x, dx by grid width, y, dy by grid height";
}

}  // namespace uavmarl
