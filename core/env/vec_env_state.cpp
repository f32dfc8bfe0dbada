// Layout of the group (E environments, N UAVs, C clinics, M = tasks.max_active), every
// struct stored field by field so the file is deterministic and readable from h5py:
//   attributes  format, num_envs, fleet_size, env_config ("key = value" lines), and the
//               column names of each table below (checked on load: another build's
//               layout is refused rather than misread)
//   seed                 uint64 []         the VecEnv's seed (episode seeds derive from it)
//   facility_cells       int64 [D+C, 2]    the scenario's depots then clinics
//   episodes_started     uint64 [E]
//   rng                  uint64 [E, 4]     xoshiro256** state
//   counters             int64 [E, 3]      step, next_task_id, stamp
//   last                 int64 [E, 3]      the last StepResult
//   metrics_seed         uint64 [E]
//   metrics_counts       int64 [E, *]      the integer and flag fields of EpisodeMetrics
//   metrics_reals        float64 [E, *]    its real fields (for_each_metric_field's order)
//   uavs                 int64 [E, N, 7]   x, y, payload, task_id, grounded, delivered,
//                                          last_move
//   uav_battery_wh       float64 [E, N]
//   task_count           int64 [E]
//   tasks                int64 [E, M, 10]  the active tasks, creation order, zero-padded
//   inventory            float64 [E, C]
//   restock_open         uint8 [E, C]
//   known                int64 [E, N, N, 3]  x, y, step of what UAV i knows of UAV j
#include "core/env/vec_env_state.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/config/config.h"
#include "core/config/schema.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/check.h"

namespace uavmarl {
namespace {

constexpr std::string_view kFormat = "uavmarl.vec_env_state/2";

// A field added to one of these structs must be saved and loaded here too; these sizes
// make the build fail until it is (update them with the tables below).
static_assert(sizeof(Uav) == 40, "Uav changed: update kUavColumns in vec_env_state.cpp");
// The codec is driven by for_each_metric_field; this size catches a field added to the
// struct but not to that list (which would otherwise restore as zero after a resume).
static_assert(sizeof(EpisodeMetrics) == 296,
              "EpisodeMetrics changed: list the new field in for_each_metric_field");
static_assert(sizeof(Task) == 32, "Task changed: update kTaskColumns in vec_env_state.cpp");
static_assert(sizeof(Sighting) == 12, "Sighting changed: update kKnownColumns");
static_assert(sizeof(StepResult) == 3, "StepResult changed: update kLastColumns");
static_assert(sizeof(EnvState) == 48 + sizeof(EpisodeMetrics) + 5 * 24,
              "EnvState changed: save and load the new member in vec_env_state.cpp");

constexpr const char* kCounterColumns = "step,next_task_id,stamp";
constexpr const char* kLastColumns = "terminated,truncated,success";
constexpr const char* kUavColumns = "x,y,payload,task_id,grounded,delivered,last_move";
constexpr const char* kTaskColumns =
    "id,source_depot,target_clinic,urgency,created_step,deadline_step,holder,late,restock,"
    "patient_alive";
constexpr const char* kKnownColumns = "x,y,step";

constexpr int kCounterWidth = 3, kLastWidth = 3, kUavWidth = 7, kTaskWidth = 10, kKnownWidth = 3;

// EpisodeMetrics, driven by its one field list (for_each_metric_field): integer and flag
// fields go to metrics_counts, real ones to metrics_reals, in the list's order.
struct MetricsLayout {
  std::string counts, reals;  // comma-separated column names
  int count_width = 0, real_width = 0;
};

const MetricsLayout& metrics_layout() {
  static const MetricsLayout layout = [] {
    MetricsLayout l;
    const EpisodeMetrics m;
    for_each_metric_field(m, [&]<class T>(std::string_view name, const T&) {
      std::string& columns = std::is_floating_point_v<T> ? l.reals : l.counts;
      int& width = std::is_floating_point_v<T> ? l.real_width : l.count_width;
      columns += (columns.empty() ? "" : ",") + std::string(name);
      ++width;
    });
    return l;
  }();
  return layout;
}

// Each table's column list is written as an attribute named after its dataset.
struct Table {
  const char* dataset;
  std::string columns;
};
const std::vector<Table>& tables() {
  static const std::vector<Table> list = {{"counters", kCounterColumns},
                                          {"last", kLastColumns},
                                          {"metrics_counts", metrics_layout().counts},
                                          {"metrics_reals", metrics_layout().reals},
                                          {"uavs", kUavColumns},
                                          {"tasks", kTaskColumns},
                                          {"known", kKnownColumns}};
  return list;
}

std::string columns_attr(const char* dataset) { return std::string(dataset) + "_columns"; }

// One "key = value" line per environment key: what must match for a state to be resumed.
std::string env_config_text(const EnvConfig& env) {
  config::Schema schema;
  declare_env_keys(schema);
  config::Config config(schema);
  set_env_keys(config, env);
  std::string text;
  for (const auto& spec : schema.keys()) {
    text += spec.name + " = " + config.get_text(spec.name) + "\n";
  }
  return text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  size_t begin = 0;
  while (begin < text.size()) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return lines;
}

// "tasks.max_active = 10 in the checkpoint, 12 in this run; ..." for the keys that differ.
std::string config_differences(const std::string& saved, const std::string& current) {
  const auto saved_lines = lines_of(saved);
  const auto current_lines = lines_of(current);
  std::string out;
  auto add = [&](const std::string& item) { out += (out.empty() ? "" : "; ") + item; };
  for (const std::string& line : saved_lines) {
    const std::string key = line.substr(0, line.find(" = "));
    const std::string saved_value = line.substr(std::min(line.size(), key.size() + 3));
    bool found = false;
    for (const std::string& other : current_lines) {
      if (other.compare(0, key.size() + 3, key + " = ") != 0) continue;
      found = true;
      const std::string value = other.substr(key.size() + 3);
      if (value != saved_value) {
        add(key + " = " + saved_value + " in the checkpoint, " + value + " in this run");
      }
    }
    if (!found) add(key + " is in the checkpoint but not in this build");
  }
  if (out.empty()) out = "the keys differ between builds";
  return out;
}

std::vector<int64_t> facility_cells(const Scenario& scenario) {
  std::vector<int64_t> cells;
  for (const auto* facilities : {&scenario.depots(), &scenario.clinics()}) {
    for (const Facility& f : *facilities) {
      cells.push_back(f.cell.x);
      cells.push_back(f.cell.y);
    }
  }
  return cells;
}

std::string dims_text(const std::vector<hsize_t>& dims) {
  std::string text = "[";
  for (size_t i = 0; i < dims.size(); ++i) text += (i ? ", " : "") + std::to_string(dims[i]);
  return text + "]";
}

std::string where(h5::Location group) { return h5::object_name(group.id()); }

// Reads NAME and checks its shape: another shape means the group is damaged (the
// attributes that size it were already checked against this run).
template <h5::Numeric T>
std::vector<T> read_checked(h5::Location group, std::string_view name,
                            const std::vector<hsize_t>& dims) {
  h5::Array<T> array = h5::read_array<T>(group, name);
  if (array.dims != dims) {
    throw RunError(where(group) + ": dataset '" + std::string(name) + "' has shape " +
                   dims_text(array.dims) + ", expected " + dims_text(dims) +
                   "; the checkpoint is damaged");
  }
  return std::move(array.data);
}

// Narrows a stored integer into its field, refusing what does not fit.
struct Narrow {
  h5::Location group;
  std::string_view dataset;
  int operator()(int64_t value) const {
    if (value < INT32_MIN || value > INT32_MAX) fail(value);
    return static_cast<int>(value);
  }
  bool flag(int64_t value) const {
    if (value != 0 && value != 1) fail(value);
    return value == 1;
  }
  [[noreturn]] void fail(int64_t value) const {
    throw RunError(where(group) + ": dataset '" + std::string(dataset) + "' holds " +
                   std::to_string(value) +
                   ", which does not fit its field; the checkpoint is "
                   "damaged");
  }
};

void pack_metrics(const EpisodeMetrics& m, int64_t* counts, double* reals) {
  for_each_metric_field(m, [&]<class T>(std::string_view, const T& field) {
    if constexpr (std::is_floating_point_v<T>) {
      *reals++ = field;
    } else {
      *counts++ = static_cast<int64_t>(field);
    }
  });
}

EpisodeMetrics unpack_metrics(const int64_t* counts, const double* reals, uint64_t seed,
                              const Narrow& narrow) {
  EpisodeMetrics m;
  m.seed = seed;
  for_each_metric_field(m, [&]<class T>(std::string_view, T& field) {
    if constexpr (std::is_floating_point_v<T>) {
      field = *reals++;
    } else if constexpr (std::is_same_v<T, bool>) {
      field = narrow.flag(*counts++);
    } else if constexpr (std::is_same_v<T, int>) {
      field = narrow(*counts++);
    } else {
      field = *counts++;
    }
  });
  return m;
}

void pack_task(const Task& t, int64_t* row) {
  const int64_t values[kTaskWidth] = {
      t.id,           t.source_depot,  t.target_clinic, static_cast<int>(t.urgency),
      t.created_step, t.deadline_step, t.holder,        t.late,
      t.restock,      t.patient_alive};
  std::copy(values, values + kTaskWidth, row);
}

Task unpack_task(const int64_t* row, const Narrow& narrow) {
  Task t;
  t.id = narrow(row[0]);
  t.source_depot = narrow(row[1]);
  t.target_clinic = narrow(row[2]);
  t.urgency = static_cast<Urgency>(narrow(row[3]));  // range checked by Env::import_state
  t.created_step = narrow(row[4]);
  t.deadline_step = narrow(row[5]);
  t.holder = narrow(row[6]);
  t.late = narrow.flag(row[7]);
  t.restock = narrow.flag(row[8]);
  t.patient_alive = narrow.flag(row[9]);
  return t;
}

// The checks that tell "another run" (UsageError) from "damaged" (RunError, from here on).
void check_compatible(h5::Location group, const VecEnv& envs) {
  const std::string name = where(group);
  if (!h5::has_attr(group, "format")) {
    throw RunError(name + " holds no environment state (attribute 'format' is missing)");
  }
  const std::string format = h5::read_string_attr(group, "format");
  if (format != kFormat) {
    throw UsageError(name + " holds environment state in format '" + format +
                     "'; this build reads '" + std::string(kFormat) + "'");
  }
  const int64_t saved_envs = h5::read_int_attr(group, "num_envs");
  const int64_t saved_fleet = h5::read_int_attr(group, "fleet_size");
  if (saved_envs != envs.num_envs() || saved_fleet != envs.fleet_size()) {
    throw UsageError(name + ": checkpoint holds " + std::to_string(saved_envs) +
                     " environments of " + std::to_string(saved_fleet) + " UAVs; this run has " +
                     std::to_string(envs.num_envs()) + " of " + std::to_string(envs.fleet_size()));
  }
  const std::string saved_config = h5::read_string_attr(group, "env_config");
  const std::string config = env_config_text(envs.env(0).config());
  if (saved_config != config) {
    throw UsageError(name + ": the checkpoint's environments were configured otherwise: " +
                     config_differences(saved_config, config));
  }
  const uint64_t seed = read_checked<uint64_t>(group, "seed", {}).front();
  if (seed != envs.seed()) {
    throw UsageError(name + ": the checkpoint's environments were seeded with " +
                     std::to_string(seed) + "; this run's with " + std::to_string(envs.seed()));
  }
  const Scenario& scenario = envs.env(0).scenario();
  const std::vector<int64_t> cells = facility_cells(scenario);
  const hsize_t facilities = cells.size() / 2;
  if (read_checked<int64_t>(group, "facility_cells", {facilities, 2}) != cells) {
    throw UsageError(name + ": the checkpoint's depots and clinics stand in other cells than " +
                     "those of this run's scenario (" + scenario.origin() + ")");
  }
  for (const Table& table : tables()) {
    const std::string columns = h5::read_string_attr(group, columns_attr(table.dataset));
    if (columns != table.columns) {
      throw UsageError(name + ": dataset '" + table.dataset + "' has columns '" + columns +
                       "'; this build expects '" + table.columns + "'");
    }
  }
}

}  // namespace

void save_vec_env_state(h5::Location group, const VecEnv& envs) {
  const int num_envs = envs.num_envs();
  const auto e = static_cast<hsize_t>(num_envs);
  const auto n = static_cast<hsize_t>(envs.fleet_size());
  const EnvConfig& config = envs.env(0).config();
  const Scenario& scenario = envs.env(0).scenario();
  const auto c = static_cast<hsize_t>(scenario.clinics().size());
  const auto m = static_cast<hsize_t>(config.max_active);

  std::vector<uint64_t> episodes(e), rng(e * 4), metrics_seed(e);
  std::vector<int64_t> counters(e * kCounterWidth), last(e * kLastWidth),
      metrics_counts(e * metrics_layout().count_width), uavs(e * n * kUavWidth), task_count(e),
      tasks(e * m * kTaskWidth, 0), known(e * n * n * kKnownWidth);
  std::vector<double> metrics_reals(e * metrics_layout().real_width), battery(e * n),
      inventory(e * c);
  std::vector<uint8_t> restock_open(e * c);
  for (int k = 0; k < num_envs; ++k) {
    const EnvState s = envs.env(k).export_state();
    episodes[k] = envs.episodes_started(k);
    std::copy(s.rng.begin(), s.rng.end(), rng.begin() + 4 * k);
    const int64_t counter_row[kCounterWidth] = {s.step, s.next_task_id, s.stamp};
    std::copy(counter_row, counter_row + kCounterWidth, counters.begin() + kCounterWidth * k);
    const int64_t last_row[kLastWidth] = {s.last.terminated, s.last.truncated, s.last.success};
    std::copy(last_row, last_row + kLastWidth, last.begin() + kLastWidth * k);
    metrics_seed[k] = s.metrics.seed;
    pack_metrics(s.metrics, &metrics_counts[metrics_layout().count_width * k],
                 &metrics_reals[metrics_layout().real_width * k]);
    for (hsize_t i = 0; i < n; ++i) {
      const Uav& u = s.uavs[i];
      const int64_t row[kUavWidth] = {u.cell.x,   u.cell.y,    u.payload,  u.task_id,
                                      u.grounded, u.delivered, u.last_move};
      std::copy(row, row + kUavWidth,
                uavs.begin() + static_cast<ptrdiff_t>((k * n + i) * kUavWidth));
      battery[k * n + i] = s.uavs[i].battery_wh;
    }
    task_count[k] = static_cast<int64_t>(s.tasks.size());
    for (size_t t = 0; t < s.tasks.size(); ++t)
      pack_task(s.tasks[t], &tasks[(k * m + t) * kTaskWidth]);
    std::copy(s.inventory.begin(), s.inventory.end(),
              inventory.begin() + static_cast<ptrdiff_t>(k * c));
    std::copy(s.restock_open.begin(), s.restock_open.end(),
              restock_open.begin() + static_cast<ptrdiff_t>(k * c));
    for (hsize_t j = 0; j < n * n; ++j) {
      const Sighting& seen = s.known[j];
      const int64_t row[kKnownWidth] = {seen.cell.x, seen.cell.y, seen.step};
      std::copy(row, row + kKnownWidth,
                known.begin() + static_cast<ptrdiff_t>((k * n * n + j) * kKnownWidth));
    }
  }

  h5::write_string_attr(group, "format", kFormat);
  h5::write_int_attr(group, "num_envs", num_envs);
  h5::write_int_attr(group, "fleet_size", envs.fleet_size());
  h5::write_string_attr(group, "env_config", env_config_text(config));
  for (const Table& table : tables()) {
    h5::write_string_attr(group, columns_attr(table.dataset), table.columns);
  }
  const uint64_t seed = envs.seed();
  h5::write_array<uint64_t>(group, "seed", &seed, {});
  const std::vector<int64_t> cells = facility_cells(scenario);
  h5::write_array<int64_t>(group, "facility_cells", std::span<const int64_t>(cells),
                           {cells.size() / 2, 2});
  auto write = [&]<class T>(const char* name, const std::vector<T>& data,
                            const std::vector<hsize_t>& dims) {
    h5::write_array<T>(group, name, std::span<const T>(data), dims);
  };
  write("episodes_started", episodes, {e});
  write("rng", rng, {e, 4});
  write("counters", counters, {e, kCounterWidth});
  write("last", last, {e, kLastWidth});
  write("metrics_seed", metrics_seed, {e});
  write("metrics_counts", metrics_counts, {e, metrics_layout().count_width});
  write("metrics_reals", metrics_reals, {e, metrics_layout().real_width});
  write("uavs", uavs, {e, n, kUavWidth});
  write("uav_battery_wh", battery, {e, n});
  write("task_count", task_count, {e});
  write("tasks", tasks, {e, m, kTaskWidth});
  write("inventory", inventory, {e, c});
  write("restock_open", restock_open, {e, c});
  write("known", known, {e, n, n, kKnownWidth});
}

void load_vec_env_state(h5::Location group, VecEnv& envs) {
  check_compatible(group, envs);
  const int num_envs = envs.num_envs();
  const auto e = static_cast<hsize_t>(num_envs);
  const auto n = static_cast<hsize_t>(envs.fleet_size());
  const auto c = static_cast<hsize_t>(envs.env(0).scenario().clinics().size());
  const auto m = static_cast<hsize_t>(envs.env(0).config().max_active);

  const auto episodes = read_checked<uint64_t>(group, "episodes_started", {e});
  const auto rng = read_checked<uint64_t>(group, "rng", {e, 4});
  const auto counters = read_checked<int64_t>(group, "counters", {e, kCounterWidth});
  const auto last = read_checked<int64_t>(group, "last", {e, kLastWidth});
  const auto metrics_seed = read_checked<uint64_t>(group, "metrics_seed", {e});
  const auto metrics_counts =
      read_checked<int64_t>(group, "metrics_counts", {e, metrics_layout().count_width});
  const auto metrics_reals =
      read_checked<double>(group, "metrics_reals", {e, metrics_layout().real_width});
  const auto uavs = read_checked<int64_t>(group, "uavs", {e, n, kUavWidth});
  const auto battery = read_checked<double>(group, "uav_battery_wh", {e, n});
  const auto task_count = read_checked<int64_t>(group, "task_count", {e});
  const auto tasks = read_checked<int64_t>(group, "tasks", {e, m, kTaskWidth});
  const auto inventory = read_checked<double>(group, "inventory", {e, c});
  const auto restock_open = read_checked<uint8_t>(group, "restock_open", {e, c});
  const auto known = read_checked<int64_t>(group, "known", {e, n, n, kKnownWidth});

  // Every environment is decoded and checked before the first is restored, so a damaged
  // group leaves ENVS as it was.
  std::vector<EnvState> states(e);
  for (int k = 0; k < num_envs; ++k) {
    EnvState& s = states[k];
    std::copy_n(rng.begin() + 4 * k, 4, s.rng.begin());
    const Narrow counter{group, "counters"};
    s.step = counter(counters[kCounterWidth * k]);
    s.next_task_id = counter(counters[kCounterWidth * k + 1]);
    const int64_t stamp = counters[kCounterWidth * k + 2];
    if (stamp < 0 || stamp > UINT32_MAX) counter.fail(stamp);
    s.stamp = static_cast<uint32_t>(stamp);
    const Narrow last_flag{group, "last"};
    s.last.terminated = last_flag.flag(last[kLastWidth * k]);
    s.last.truncated = last_flag.flag(last[kLastWidth * k + 1]);
    s.last.success = last_flag.flag(last[kLastWidth * k + 2]);
    s.metrics = unpack_metrics(&metrics_counts[metrics_layout().count_width * k],
                               &metrics_reals[metrics_layout().real_width * k], metrics_seed[k],
                               Narrow{group, "metrics_counts"});
    const Narrow uav_field{group, "uavs"};
    s.uavs.resize(n);
    for (hsize_t i = 0; i < n; ++i) {
      const int64_t* row = &uavs[(k * n + i) * kUavWidth];
      Uav& u = s.uavs[i];
      u.cell = {uav_field(row[0]), uav_field(row[1])};
      u.payload = uav_field(row[2]);
      u.task_id = uav_field(row[3]);
      u.grounded = uav_field.flag(row[4]);
      u.delivered = uav_field(row[5]);
      u.last_move = uav_field(row[6]);
      u.battery_wh = battery[k * n + i];
    }
    if (task_count[k] < 0 || static_cast<hsize_t>(task_count[k]) > m) {
      Narrow{group, "task_count"}.fail(task_count[k]);
    }
    const Narrow task_field{group, "tasks"};
    for (int64_t t = 0; t < task_count[k]; ++t) {
      s.tasks.push_back(unpack_task(&tasks[(k * m + t) * kTaskWidth], task_field));
    }
    s.inventory.assign(inventory.begin() + static_cast<ptrdiff_t>(k * c),
                       inventory.begin() + static_cast<ptrdiff_t>((k + 1) * c));
    s.restock_open.assign(restock_open.begin() + static_cast<ptrdiff_t>(k * c),
                          restock_open.begin() + static_cast<ptrdiff_t>((k + 1) * c));
    const Narrow known_field{group, "known"};
    s.known.resize(n * n);
    for (hsize_t j = 0; j < n * n; ++j) {
      const int64_t* row = &known[(k * n * n + j) * kKnownWidth];
      s.known[j] = {{known_field(row[0]), known_field(row[1])}, known_field(row[2])};
    }
  }
  for (int k = 0; k < num_envs; ++k) {
    try {
      envs.check_env_state(k, states[k]);
    } catch (const std::invalid_argument& error) {
      throw RunError(where(group) + ": environment " + std::to_string(k) + ": " + error.what() +
                     "; the checkpoint is damaged");
    }
  }
  for (int k = 0; k < num_envs; ++k) envs.import_env_state(k, states[k], episodes[k]);
}

}  // namespace uavmarl
