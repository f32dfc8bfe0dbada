// The state of a served simulation as JSON (core/serve/API.md, "State"): what GET
// /api/state sends and what the page draws. Live and replay sessions share it, so a
// replayed episode and a live one read the same. Names of metrics are those of
// for_each_metric_field (core/env/episode_metrics.h), the columns of the result files.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/env/env.h"

namespace uavmarl {

// What a session adds to the Env's own state.
struct SessionView {
  std::string_view mode;  // "live" or "replay"
  int episode = 0;        // live: episodes begun since start; replay: the recorded index
  std::uint64_t seed = 0;
  bool paused = false;
  double steps_per_second = 0.0;
  // Recent cells of every UAV, oldest first, the current cell last (may be empty).
  std::span<const std::vector<Cell>> trails;
};

// "critical", "urgent", "standard".
const char* urgency_name(Urgency urgency);
std::optional<Urgency> urgency_from_name(std::string_view name);

// Latitude and longitude of a cell's centre: the inverse of project_to_grid
// (core/env/RULES.md section 1).
struct LatLon {
  double lat = 0.0;
  double lon = 0.0;
};
LatLon cell_centre(Cell cell, const EnvConfig& config);

// The whole state: step, time, grid, facilities, UAVs, active tasks, metrics.
nlohmann::json state_json(const Env& env, const SessionView& session);

// What changed from BEFORE to AFTER (both from state_json of the same episode): the
// scalars that differ, the UAVs that differ (by id), every active task (at most
// tasks.max_active, so sent whole), the clinics' inventories when one moved, and the
// metrics that differ. The page merges it into its copy of the state.
nlohmann::json state_delta(const nlohmann::json& before, const nlohmann::json& after);

// VALUE as the text the server sends. Names and paths from files or clients may be invalid
// UTF-8: such bytes are replaced, never thrown on (a throw would end the server).
inline std::string json_text(const nlohmann::json& value) {
  return value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace uavmarl
