#include "core/serve/state_json.h"

#include <cmath>
#include <numbers>

namespace uavmarl {
namespace {

using nlohmann::json;

// The constants of the projection in core/env/RULES.md section 1.
constexpr double kMetresPerDegreeLon = 111320.0;  // at the equator, scaled by cos(lat0)
constexpr double kMetresPerDegreeLat = 110574.0;
constexpr std::string_view kUrgencyNames[kUrgencyCount] = {"critical", "urgent", "standard"};

json cell_json(Cell c) { return json::array({c.x, c.y}); }

json grid_json(const Env& env) {
  const EnvConfig& config = env.config();
  const LatLon south_west = cell_centre({0, 0}, config);
  const LatLon north_east = cell_centre({config.grid_width - 1, config.grid_height - 1}, config);
  const double half_cell_lat = config.cell_m / 2.0 / kMetresPerDegreeLat;
  const double half_cell_lon =
      config.cell_m / 2.0 /
      (kMetresPerDegreeLon * std::cos(config.center_lat * std::numbers::pi / 180.0));
  return {{"width", config.grid_width},
          {"height", config.grid_height},
          {"cell_m", config.cell_m},
          {"center_lat", config.center_lat},
          {"center_lon", config.center_lon},
          // The outer edges of the grid, degrees.
          {"south", south_west.lat - half_cell_lat},
          {"west", south_west.lon - half_cell_lon},
          {"north", north_east.lat + half_cell_lat},
          {"east", north_east.lon + half_cell_lon}};
}

json facilities_json(const Env& env) {
  json out = json::array();
  const Scenario& scenario = env.scenario();
  for (size_t d = 0; d < scenario.depots().size(); ++d) {
    const Facility& f = scenario.depots()[d];
    out.push_back({{"name", f.name},
                   {"kind", "depot"},
                   {"index", d},
                   {"cell", cell_json(f.cell)},
                   {"lat", f.lat},
                   {"lon", f.lon}});
  }
  for (size_t c = 0; c < scenario.clinics().size(); ++c) {
    const Facility& f = scenario.clinics()[c];
    out.push_back(
        {{"name", f.name},
         {"kind", "clinic"},
         {"index", c},
         {"cell", cell_json(f.cell)},
         {"lat", f.lat},
         {"lon", f.lon},
         {"source_depot", scenario.depots()[scenario.source_depot(static_cast<int>(c))].name},
         {"inventory", env.inventory(static_cast<int>(c))}});
  }
  return out;
}

// The cell a UAV is flying to: the target clinic of the task it holds. A UAV without a
// task has no target the simulator knows of (policies choose moves, not destinations), so
// it is null then.
json target_json(const Env& env, const Uav& uav) {
  if (uav.task_id < 0) return nullptr;
  const Task* task = env.find_task(uav.task_id);
  if (!task) return nullptr;
  return cell_json(env.scenario().clinic_cell(task->target_clinic));
}

json uavs_json(const Env& env, const SessionView& session) {
  json out = json::array();
  const EnvConfig& config = env.config();
  for (size_t i = 0; i < env.uavs().size(); ++i) {
    const Uav& uav = env.uavs()[i];
    const LatLon at = cell_centre(uav.cell, config);
    json trail = json::array();
    if (i < session.trails.size()) {
      for (const Cell c : session.trails[i]) trail.push_back(cell_json(c));
    }
    out.push_back({{"id", i},
                   {"cell", cell_json(uav.cell)},
                   {"lat", at.lat},
                   {"lon", at.lon},
                   {"payload", uav.payload},
                   {"payload_max", config.payload_max},
                   {"battery_wh", uav.battery_wh},
                   {"battery_fraction", uav.battery_wh / config.battery_wh},
                   {"grounded", uav.grounded},
                   {"delivered", uav.delivered},
                   {"task", uav.task_id < 0 ? json(nullptr) : json(uav.task_id)},
                   {"target", target_json(env, uav)},
                   {"trail", std::move(trail)}});
  }
  return out;
}

const char* task_status(const Task& task) {
  if (task.holder < 0) return "pending";
  return task.late ? "late" : "held";
}

json tasks_json(const Env& env) {
  json out = json::array();
  const Scenario& scenario = env.scenario();
  for (const Task& task : env.active_tasks()) {
    const Facility& source = scenario.depots()[task.source_depot];
    const Facility& target = scenario.clinics()[task.target_clinic];
    out.push_back({{"id", task.id},
                   {"source", {{"name", source.name}, {"cell", cell_json(source.cell)}}},
                   {"target", {{"name", target.name}, {"cell", cell_json(target.cell)}}},
                   {"urgency", urgency_name(task.urgency)},
                   {"restock", task.restock},
                   {"created_step", task.created_step},
                   {"deadline_step", task.deadline_step},
                   {"remaining_steps", task.deadline_step - env.step_count()},
                   {"holder", task.holder < 0 ? json(nullptr) : json(task.holder)},
                   {"status", task_status(task)}});
  }
  return out;
}

json metrics_json(const EpisodeMetrics& metrics) {
  json out = json::object();
  for_each_metric_field(metrics, [&](const auto& name, const auto& value) {
    const double as_double = static_cast<double>(value);
    out[std::string(name)] = std::isfinite(as_double) ? json(value) : json(nullptr);
  });
  return out;
}

// Keys of the state that are the same for a whole episode: a delta never carries them.
bool is_fixed_key(const std::string& key) {
  return key == "grid" || key == "facilities" || key == "mode";
}

}  // namespace

const char* urgency_name(Urgency urgency) {
  return kUrgencyNames[static_cast<int>(urgency)].data();
}

std::optional<Urgency> urgency_from_name(std::string_view name) {
  for (int u = 0; u < kUrgencyCount; ++u) {
    if (name == kUrgencyNames[u]) return static_cast<Urgency>(u);
  }
  return std::nullopt;
}

LatLon cell_centre(Cell cell, const EnvConfig& config) {
  const double east_m = (cell.x + 0.5) * config.cell_m - config.grid_width * config.cell_m / 2.0;
  const double north_m = (cell.y + 0.5) * config.cell_m - config.grid_height * config.cell_m / 2.0;
  const double lat0_rad = config.center_lat * std::numbers::pi / 180.0;
  return {config.center_lat + north_m / kMetresPerDegreeLat,
          config.center_lon + east_m / (kMetresPerDegreeLon * std::cos(lat0_rad))};
}

nlohmann::json state_json(const Env& env, const SessionView& session) {
  const StepResult end{env.metrics().terminated, env.metrics().truncated, env.metrics().success};
  return {{"mode", session.mode},
          {"episode", session.episode},
          {"seed", std::to_string(session.seed)},  // text: all 64 bits survive JavaScript
          {"step", env.step_count()},
          {"max_steps", env.config().max_steps},
          {"step_s", env.config().step_s()},
          {"mission_time_s", env.step_count() * env.config().step_s()},
          {"paused", session.paused},
          {"steps_per_second", session.steps_per_second},
          {"done", env.done()},
          {"end", env.done() ? json{{"terminated", end.terminated},
                                    {"truncated", end.truncated},
                                    {"success", end.success}}
                             : json(nullptr)},
          {"max_active", env.config().max_active},
          {"grid", grid_json(env)},
          {"facilities", facilities_json(env)},
          {"uavs", uavs_json(env, session)},
          {"tasks", tasks_json(env)},
          {"metrics", metrics_json(env.metrics())}};
}

nlohmann::json state_delta(const nlohmann::json& before, const nlohmann::json& after) {
  json delta = json::object();
  for (const auto& [key, value] : after.items()) {
    if (is_fixed_key(key) || key == "uavs" || key == "metrics") continue;
    if (key == "tasks" || !before.contains(key) || before[key] != value) delta[key] = value;
  }
  json uavs = json::array();
  const json& old_uavs = before.at("uavs");
  const json& new_uavs = after.at("uavs");
  for (size_t i = 0; i < new_uavs.size(); ++i) {
    if (i >= old_uavs.size() || old_uavs[i] != new_uavs[i]) uavs.push_back(new_uavs[i]);
  }
  delta["uavs"] = std::move(uavs);
  json inventory = json::array();
  bool inventory_moved = false;
  const json& old_facilities = before.at("facilities");
  for (size_t f = 0; f < after.at("facilities").size(); ++f) {
    const json& facility = after["facilities"][f];
    if (facility["kind"] != "clinic") continue;
    inventory.push_back(facility["inventory"]);
    if (f >= old_facilities.size() || old_facilities[f]["inventory"] != facility["inventory"])
      inventory_moved = true;
  }
  if (inventory_moved) delta["inventory"] = std::move(inventory);
  json metrics = json::object();
  for (const auto& [name, value] : after.at("metrics").items()) {
    if (!before["metrics"].contains(name) || before["metrics"][name] != value)
      metrics[name] = value;
  }
  delta["metrics"] = std::move(metrics);
  return delta;
}

}  // namespace uavmarl
