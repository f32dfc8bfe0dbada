#include "core/serve/replay_file.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <new>

#include "core/config/config.h"
#include "core/config/ini_source.h"
#include "core/config/text_file.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/dataset.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"

namespace uavmarl {
namespace {

// Deflate packs at most about 1032 bytes into one; a dataset declaring more than that
// many times what it stores was never written (or its extent was forged).
constexpr std::uint64_t kMaxCompressionRatio = 1100;
// Below this a dataset is read without the comparison: small tables of few chunks.
constexpr std::uint64_t kUncheckedBytes = 1 << 20;

// The reader's refusals all start alike and end with what to do.
[[noreturn]] void damaged(const std::string& path, const std::string& what) {
  throw UsageError("--replay: '" + path + "': " + what + "; the file is damaged");
}

h5::File open_result(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw UsageError("--replay: '" + path + "' is not a file");
  }
  try {
    return h5::File::open_read_only(path);
  } catch (const RunError& e) {
    throw UsageError("--replay: '" + path + "' is not a readable HDF5 file (" + e.what() + ")");
  }
}

// Opens dataset NAME, refusing one that is missing or declares more than it stores.
h5::Dataset open_checked(const h5::Location& loc, const std::string& name, const std::string& label,
                         const std::string& path) {
  if (!h5::exists(loc, name) || h5::names_group(loc, name)) damaged(path, "no dataset " + label);
  h5::Dataset dataset = h5::open_dataset(loc, name);
  const std::uint64_t declared = dataset.declared_bytes();
  const std::uint64_t stored = dataset.stored_bytes();
  if (declared > kUncheckedBytes && declared / kMaxCompressionRatio > stored) {
    damaged(path, label + " declares " + std::to_string(declared) + " bytes but stores " +
                      std::to_string(stored) + " (written only in part, or its size forged)");
  }
  return dataset;
}

std::string string_attr(const h5::Location& object, const char* name, const std::string& label,
                        const std::string& path) {
  if (!h5::has_attr(object, name))
    damaged(path, "no attribute '" + std::string(name) + "' " + label);
  return h5::read_string_attr(object, name);  // a RunError for another type: damaged
}

// The stored scenario.file names a file on the machine that wrote the result: read it as
// a scenario and nothing else. What is wrong with it stays unsaid beyond its name, for
// its content could be any file's (/etc/passwd's first line was printed).
std::shared_ptr<const Scenario> stored_scenario(const EnvConfig& env, const std::string& path) {
  if (env.scenario_file.empty()) return Scenario::load(env);
  try {
    return Scenario::load(env);
  } catch (const UsageError&) {
    throw UsageError("--replay: '" + path + "': its stored scenario.file '" + env.scenario_file +
                     "' is not a valid scenario file (a CSV 'name,role,lat,lon' with the stored "
                     "scenario.depots and scenario.clinics); replay on the machine that wrote "
                     "it, or where that scenario is at that path");
  }
}

EnvConfig stored_env(const h5::File& file, const config::Schema& schema, const std::string& path) {
  config::Config stored(schema);
  config::apply_ini_text(stored, string_attr(file, "config", "at the root", path),
                         path + ":config");
  return env_config_from(stored);  // every key checked as a typed one is
}

std::string recorded_policy(const h5::File& file, const std::string& path) {
  if (h5::names_group(file, "eval/summary")) {
    return string_attr(h5::open_group(file, "eval/summary"), "policy", "of /eval/summary", path);
  }
  return string_attr(file, "algorithm", "at the root", path);
}

template <class T>
void parse_number(const std::string& text, T& out, const char* what, const std::string& path) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out);
  if (error != std::errc() || end != text.data() + text.size()) {
    damaged(path, std::string(what) + " '" + text + "' is not a number");
  }
}

// One recorded array, its shape checked against WANT before a byte is read.
template <h5::Numeric T>
std::vector<T> read_shaped(const h5::Group& group, const std::string& name,
                           const std::vector<hsize_t>& want, const std::string& episode,
                           const std::string& path) {
  const std::string label = "/eval/trajectories/" + episode + "/" + name;
  const h5::Dataset dataset = open_checked(group, name, label, path);
  if (dataset.dims() != want) {
    std::string shape;
    for (const hsize_t d : want) shape += (shape.empty() ? "" : ", ") + std::to_string(d);
    damaged(path, label + " is not shaped for the stored configuration ([" + shape + "])");
  }
  return h5::read_array<T>(group, name).data;
}

struct EpisodeRows {
  std::vector<int64_t> indices;
  std::vector<std::string> seeds;
};

EpisodeRows episode_rows(const h5::File& file, const std::string& path) {
  open_checked(file, "eval/episodes", "/eval/episodes", path);
  EpisodeRows rows{h5::read_column<int64_t>(file, "eval/episodes", "episode"),
                   h5::read_column<std::string>(file, "eval/episodes", "seed")};
  if (rows.indices.size() != rows.seeds.size()) damaged(path, "/eval/episodes is ragged");
  return rows;
}

RecordedEpisode read_episode(const h5::File& file, const std::string& name, const EnvConfig& env,
                             const EpisodeRows& rows, const std::string& path) {
  RecordedEpisode e;
  parse_number(name, e.episode, "recorded episode", path);
  const auto row = std::find(rows.indices.begin(), rows.indices.end(), e.episode);
  if (row == rows.indices.end()) {
    throw UsageError("--replay: '" + path + "': recorded episode " + name +
                     " has no row in /eval/episodes");
  }
  parse_number(rows.seeds[static_cast<size_t>(row - rows.indices.begin())], e.seed, "episode seed",
               path);
  const std::string where = "eval/trajectories/" + name;
  if (!h5::names_group(file, where)) damaged(path, "/" + where + " is not a group");
  const h5::Group group = h5::open_group(file, where);
  const auto fleet = static_cast<hsize_t>(env.fleet_size);
  const h5::Dataset actions = open_checked(group, "actions", "/" + where + "/actions", path);
  const std::vector<hsize_t> dims = actions.dims();
  if (dims.size() != 2 || dims[1] != fleet || dims[0] > static_cast<hsize_t>(env.max_steps)) {
    damaged(path, "episode " + name + " is not shaped for " + std::to_string(env.fleet_size) +
                      " UAVs and at most " + std::to_string(env.max_steps) +
                      " steps (actions, positions, final_state/positions)");
  }
  const hsize_t steps = dims[0];
  e.steps = static_cast<int>(steps);
  e.actions = read_shaped<int8_t>(group, "actions", {steps, fleet}, name, path);
  e.positions = read_shaped<int16_t>(group, "positions", {steps, fleet, 2}, name, path);
  e.final_positions = read_shaped<int16_t>(group, "final_state/positions", {fleet, 2}, name, path);
  return e;
}

RecordedRun read_run(const h5::File& file, const std::string& path, const config::Schema& schema) {
  if (!h5::has_attr(file, "config") || !h5::exists(file, "eval/episodes")) {
    throw UsageError("--replay: '" + path +
                     "' is not an evaluation result (no config attribute or /eval/episodes); "
                     "pass a file written by uavmarl eval --record K");
  }
  if (!h5::names_group(file, "eval/trajectories") ||
      h5::list_members(h5::open_group(file, "eval/trajectories")).empty()) {
    throw UsageError("--replay: '" + path +
                     "' holds no recorded episodes; run uavmarl eval with --record K (K >= 1)");
  }
  RecordedRun run;
  run.env = stored_env(file, schema, path);
  run.policy = recorded_policy(file, path);
  const EpisodeRows rows = episode_rows(file, path);
  for (const std::string& name : h5::list_members(h5::open_group(file, "eval/trajectories"))) {
    run.episodes.push_back(read_episode(file, name, run.env, rows, path));
  }
  std::sort(run.episodes.begin(), run.episodes.end(),
            [](const auto& a, const auto& b) { return a.episode < b.episode; });
  run.scenario = stored_scenario(run.env, path);
  return run;
}

}  // namespace

RecordedRun read_recorded_run(const std::string& path, const config::Schema& schema) {
  const h5::File file = open_result(path);
  try {
    return read_run(file, path, schema);
  } catch (const UsageError&) {
    throw;
  } catch (const std::bad_alloc&) {
    damaged(path, "it declares more data than this machine can hold");
  } catch (const std::exception& e) {  // HDF5's errors (RunError), a type HDF5 cannot convert
    damaged(path, e.what());
  }
}

}  // namespace uavmarl
