// Layout of the group (E environments, N UAVs, C clinics, M = tasks.max_active). Each
// part of an environment's state is a struct with a field list (core/env/env.h,
// core/env/task.h, core/env/episode_metrics.h); the codec stores a part as PART_counts
// (int64: integers, flags, enums) and, where it has reals, PART_reals (float64), one row
// per struct in the list's order, so the file is deterministic, readable from h5py, and
// has no column list other than the struct's own:
//   attributes  format, num_envs, fleet_size, env_config (the environment keys as INI), and each
//               dataset's column names (DATASET_columns, checked on load: another build's
//               layout is refused rather than misread)
//   seed                 uint64 []         the VecEnv's seed (episode seeds derive from it)
//   facility_cells       int64 [D+C, 2]    the scenario's depots then clinics
//   episodes_started     uint64 [E]
//   rng                  uint64 [E, 4]     xoshiro256** state
//   counters_counts      int64 [E, 3]      step, next_task_id, stamp
//   last_counts          int64 [E, 3]      the last StepResult
//   metrics_seed         uint64 [E]
//   metrics_counts/reals [E, *]            EpisodeMetrics but its seed
//   uavs_counts/reals    [E, N, *]         Uav
//   task_count           int64 [E]
//   tasks_counts         int64 [E, M, *]   the active tasks, creation order, zero-padded
//   inventory            float64 [E, C]
//   restock_open         uint8 [E, C]
//   known_counts         int64 [E, N, N, 3]  what UAV i knows of UAV j (Sighting)
#include "core/checkpoint/vec_env_state.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/checkpoint/field_codec.h"
#include "core/config/config.h"
#include "core/config/key_differences.h"
#include "core/config/schema.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/check.h"

namespace uavmarl {
namespace {

constexpr std::string_view kFormat = "uavmarl.vec_env_state/3";

// A field added to one of these structs must be added to its field list too; these sizes
// make the build fail until the list is checked (update them with the list).
static_assert(sizeof(Uav) == 40, "Uav changed: list the new field in for_each_uav_field");
static_assert(sizeof(EpisodeMetrics) == 296,
              "EpisodeMetrics changed: list the new field in for_each_metric_field");
static_assert(sizeof(Task) == 32, "Task changed: list the new field in for_each_task_field");
static_assert(sizeof(Sighting) == 12, "Sighting changed: update for_each_sighting_field");
static_assert(sizeof(StepResult) == 3, "StepResult changed: update for_each_step_result_field");
static_assert(sizeof(EnvState) == 48 + sizeof(EpisodeMetrics) + 5 * 24,
              "EnvState changed: save and load the new member in vec_env_state.cpp");

// The field lists as values, to pass to the codec.
constexpr auto kCounterFields = [](auto& s, auto&& v) { for_each_counter_field(s, v); };
constexpr auto kLastFields = [](auto& s, auto&& v) { for_each_step_result_field(s, v); };
constexpr auto kMetricFields = [](auto& s, auto&& v) { for_each_metric_field(s, v); };
constexpr auto kUavFields = [](auto& s, auto&& v) { for_each_uav_field(s, v); };
constexpr auto kTaskFields = [](auto& s, auto&& v) { for_each_task_field(s, v); };
constexpr auto kSightingFields = [](auto& s, auto&& v) { for_each_sighting_field(s, v); };

// One part of the state in the file: its struct's columns and, per environment, ROWS
// structs (1 for a scalar part; its leading dims after E are ROW_DIMS).
struct Part {
  std::string name;
  checkpoint::FieldColumns columns;
  std::vector<hsize_t> row_dims;  // after E
  hsize_t rows() const {
    hsize_t r = 1;
    for (hsize_t d : row_dims) r *= d;
    return r;
  }
  std::string counts_name() const { return name + "_counts"; }
  std::string reals_name() const { return name + "_reals"; }
  std::vector<hsize_t> dims(hsize_t envs, int width) const {
    std::vector<hsize_t> d = {envs};
    d.insert(d.end(), row_dims.begin(), row_dims.end());
    d.push_back(static_cast<hsize_t>(width));
    return d;
  }
};

struct Parts {
  Part counters, last, metrics, uavs, tasks, known;
  std::vector<const Part*> all() const {
    return {&counters, &last, &metrics, &uavs, &tasks, &known};
  }
};

Parts parts_for(hsize_t fleet, hsize_t max_active) {
  using checkpoint::field_columns;
  return {{"counters", field_columns<EnvState>(kCounterFields), {}},
          {"last", field_columns<StepResult>(kLastFields), {}},
          {"metrics", field_columns<EpisodeMetrics>(kMetricFields), {}},
          {"uavs", field_columns<Uav>(kUavFields), {fleet}},
          {"tasks", field_columns<Task>(kTaskFields), {max_active}},
          {"known", field_columns<Sighting>(kSightingFields), {fleet, fleet}}};
}

// A part's rows of every environment, as they are written.
struct PartData {
  std::vector<int64_t> counts;
  std::vector<double> reals;
  PartData(const Part& part, hsize_t envs)
      : counts(envs * part.rows() * part.columns.count_width, 0),
        reals(envs * part.rows() * part.columns.real_width, 0.0) {}
  template <class S, class List>
  void pack(const Part& part, size_t row, const S& s, List list) {
    checkpoint::pack_fields(s, list, counts.data() + row * part.columns.count_width,
                            reals.data() + row * part.columns.real_width);
  }
};

std::string columns_attr(const std::string& dataset) { return dataset + "_columns"; }

// The environment keys of ENV: what must match for a state to be resumed. Stored as its
// INI text (Config::to_ini, without comments).
config::Config env_config(const EnvConfig& env) {
  static const config::Schema schema = [] {
    config::Schema s;
    declare_env_keys(s);
    return s;
  }();
  config::Config config(schema);
  set_env_keys(config, env);
  return config;
}

// "tasks.max_active = 10 in the checkpoint, 12 in this run; ..." for the keys that differ.
std::string describe(const std::vector<config::KeyDifference>& differences) {
  std::string out;
  for (const auto& d : differences) {
    out += (out.empty() ? "" : "; ") +
           (d.wanted == config::kNoSuchKey
                ? d.key + " is in the checkpoint but not in this build"
                : d.key + " = " + d.stored + " in the checkpoint, " + d.wanted + " in this run");
  }
  return out.empty() ? "the keys differ between builds" : out;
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

// A stored value that does not fit its field: the group is damaged.
[[noreturn]] void damaged_value(h5::Location group, std::string_view dataset, int64_t value) {
  throw RunError(where(group) + ": dataset '" + std::string(dataset) + "' holds " +
                 std::to_string(value) + ", which does not fit its field; the checkpoint is " +
                 "damaged");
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
  const config::Config config = env_config(envs.env(0).config());
  if (saved_config != config.to_ini(false)) {
    throw UsageError(
        name + ": the checkpoint's environments were configured otherwise: " +
        describe(config::stored_key_differences(saved_config, config, name + " env_config")));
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
  const Parts parts = parts_for(static_cast<hsize_t>(envs.fleet_size()),
                                static_cast<hsize_t>(envs.env(0).config().max_active));
  const auto check_columns = [&](const std::string& dataset, const std::string& expected) {
    const std::string columns = h5::read_string_attr(group, columns_attr(dataset));
    if (columns != expected) {
      throw UsageError(name + ": dataset '" + dataset + "' has columns '" + columns +
                       "'; this build expects '" + expected + "'");
    }
  };
  for (const Part* part : parts.all()) {
    check_columns(part->counts_name(), part->columns.counts);
    if (part->columns.real_width > 0) check_columns(part->reals_name(), part->columns.reals);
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
  const Parts parts = parts_for(n, m);

  std::vector<uint64_t> episodes(e), rng(e * 4), metrics_seed(e);
  std::vector<int64_t> task_count(e);
  std::vector<double> inventory(e * c);
  std::vector<uint8_t> restock_open(e * c);
  PartData counters(parts.counters, e), last(parts.last, e), metrics(parts.metrics, e),
      uavs(parts.uavs, e), tasks(parts.tasks, e), known(parts.known, e);
  for (int k = 0; k < num_envs; ++k) {
    const EnvState s = envs.env(k).export_state();
    episodes[k] = envs.episodes_started(k);
    std::copy(s.rng.state().begin(), s.rng.state().end(), rng.begin() + 4 * k);
    counters.pack(parts.counters, k, s, kCounterFields);
    last.pack(parts.last, k, s.last, kLastFields);
    metrics_seed[k] = s.metrics.seed;
    metrics.pack(parts.metrics, k, s.metrics, kMetricFields);
    for (hsize_t i = 0; i < n; ++i) uavs.pack(parts.uavs, k * n + i, s.uavs[i], kUavFields);
    task_count[k] = static_cast<int64_t>(s.tasks.size());
    for (size_t t = 0; t < s.tasks.size(); ++t) {
      tasks.pack(parts.tasks, k * m + t, s.tasks[t], kTaskFields);
    }
    std::copy(s.inventory.begin(), s.inventory.end(),
              inventory.begin() + static_cast<ptrdiff_t>(k * c));
    std::copy(s.restock_open.begin(), s.restock_open.end(),
              restock_open.begin() + static_cast<ptrdiff_t>(k * c));
    for (hsize_t j = 0; j < n * n; ++j) {
      known.pack(parts.known, k * n * n + j, s.known[j], kSightingFields);
    }
  }

  h5::write_string_attr(group, "format", kFormat);
  h5::write_int_attr(group, "num_envs", num_envs);
  h5::write_int_attr(group, "fleet_size", envs.fleet_size());
  h5::write_string_attr(group, "env_config", env_config(config).to_ini(false));
  const uint64_t seed = envs.seed();
  h5::write_array<uint64_t>(group, "seed", &seed, {});
  const std::vector<int64_t> cells = facility_cells(scenario);
  h5::write_array<int64_t>(group, "facility_cells", std::span<const int64_t>(cells),
                           {cells.size() / 2, 2});
  auto write = [&]<class T>(const std::string& name, const std::vector<T>& data,
                            const std::vector<hsize_t>& dims) {
    h5::write_array<T>(group, name, std::span<const T>(data), dims);
  };
  auto write_part = [&](const Part& part, const PartData& data) {
    write(part.counts_name(), data.counts, part.dims(e, part.columns.count_width));
    h5::write_string_attr(group, columns_attr(part.counts_name()), part.columns.counts);
    if (part.columns.real_width == 0) return;
    write(part.reals_name(), data.reals, part.dims(e, part.columns.real_width));
    h5::write_string_attr(group, columns_attr(part.reals_name()), part.columns.reals);
  };
  write("episodes_started", episodes, {e});
  write("rng", rng, {e, 4});
  write_part(parts.counters, counters);
  write_part(parts.last, last);
  write("metrics_seed", metrics_seed, {e});
  write_part(parts.metrics, metrics);
  write_part(parts.uavs, uavs);
  write("task_count", task_count, {e});
  write_part(parts.tasks, tasks);
  write("inventory", inventory, {e, c});
  write("restock_open", restock_open, {e, c});
  write_part(parts.known, known);
}

namespace {

// A part's rows as read, checked for shape.
struct ReadPart {
  const Part& part;
  std::vector<int64_t> counts;
  std::vector<double> reals;
  ReadPart(h5::Location group, const Part& p, hsize_t envs) : part(p) {
    counts = read_checked<int64_t>(group, p.counts_name(), p.dims(envs, p.columns.count_width));
    if (p.columns.real_width > 0) {
      reals = read_checked<double>(group, p.reals_name(), p.dims(envs, p.columns.real_width));
    }
  }
  template <class S, class List>
  void unpack(h5::Location group, size_t row, S& s, List list) const {
    checkpoint::unpack_fields(s, list, counts.data() + row * part.columns.count_width,
                              reals.data() + row * part.columns.real_width, [&](int64_t value) {
                                damaged_value(group, part.counts_name(), value);
                              });
  }
};

}  // namespace

void load_vec_env_state(h5::Location group, VecEnv& envs) {
  check_compatible(group, envs);
  const int num_envs = envs.num_envs();
  const auto e = static_cast<hsize_t>(num_envs);
  const auto n = static_cast<hsize_t>(envs.fleet_size());
  const auto c = static_cast<hsize_t>(envs.env(0).scenario().clinics().size());
  const auto m = static_cast<hsize_t>(envs.env(0).config().max_active);
  const Parts parts = parts_for(n, m);

  const auto episodes = read_checked<uint64_t>(group, "episodes_started", {e});
  const auto rng = read_checked<uint64_t>(group, "rng", {e, 4});
  const ReadPart counters(group, parts.counters, e), last(group, parts.last, e),
      metrics(group, parts.metrics, e), uavs(group, parts.uavs, e), tasks(group, parts.tasks, e),
      known(group, parts.known, e);
  const auto metrics_seed = read_checked<uint64_t>(group, "metrics_seed", {e});
  const auto task_count = read_checked<int64_t>(group, "task_count", {e});
  const auto inventory = read_checked<double>(group, "inventory", {e, c});
  const auto restock_open = read_checked<uint8_t>(group, "restock_open", {e, c});

  // Every environment is decoded and checked before the first is restored, so a damaged
  // group leaves ENVS as it was.
  std::vector<EnvState> states(e);
  for (int k = 0; k < num_envs; ++k) {
    EnvState& s = states[k];
    Rng::State words;
    std::copy_n(rng.begin() + 4 * k, 4, words.begin());
    s.rng.set_state(words);
    counters.unpack(group, k, s, kCounterFields);
    last.unpack(group, k, s.last, kLastFields);
    metrics.unpack(group, k, s.metrics, kMetricFields);
    s.metrics.seed = metrics_seed[k];
    s.uavs.resize(n);
    for (hsize_t i = 0; i < n; ++i) uavs.unpack(group, k * n + i, s.uavs[i], kUavFields);
    if (task_count[k] < 0 || static_cast<hsize_t>(task_count[k]) > m) {
      damaged_value(group, "task_count", task_count[k]);
    }
    s.tasks.resize(static_cast<size_t>(task_count[k]));
    for (size_t t = 0; t < s.tasks.size(); ++t) {
      tasks.unpack(group, k * m + t, s.tasks[t], kTaskFields);
    }
    s.inventory.assign(inventory.begin() + static_cast<ptrdiff_t>(k * c),
                       inventory.begin() + static_cast<ptrdiff_t>((k + 1) * c));
    s.restock_open.assign(restock_open.begin() + static_cast<ptrdiff_t>(k * c),
                          restock_open.begin() + static_cast<ptrdiff_t>((k + 1) * c));
    s.known.resize(n * n);
    for (hsize_t j = 0; j < n * n; ++j) {
      known.unpack(group, k * n * n + j, s.known[j], kSightingFields);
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
