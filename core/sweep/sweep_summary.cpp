#include "core/sweep/sweep_summary.h"
#include "core/io/atomic_file.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <system_error>

#include "core/error.h"
#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "core/run/train_job.h"
#include "core/sweep/cell_status.h"
#include "core/sweep/config_difference.h"

namespace uavmarl::sweep {
namespace {

namespace fs = std::filesystem;

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

// Summary column <- /eval/summary attribute.
struct EvalMetric {
  const char* column;
  const char* attribute;
};
constexpr EvalMetric kEvalMetrics[] = {
    {"eval_episodes", "episodes"},
    {"success_rate", "success_mean"},
    {"mission_time_s", "mission_time_s_mean"},
    {"episode_return", "episode_return_mean"},
    {"delivered", "delivered_mean"},
    {"delivered_on_time", "delivered_on_time_mean"},
    {"on_time_rate", "on_time_rate_mean"},
    {"deaths", "deaths_mean"},
    {"energy_wh", "energy_wh_mean"},
    {"distance_km", "distance_km_mean"},
    {"eval_wall_s", "wall_s"},
};

// Summary column <- last row of a /train/curve column ("" for the row count).
struct CurveMetric {
  const char* column;
  const char* field;
};
constexpr CurveMetric kCurveMetrics[] = {
    {"train_iterations", ""},
    {"train_env_steps", "env_steps"},
    {"train_agent_steps", "agent_steps"},
    {"train_wall_s", "wall_s"},
    {"train_final_success_rate", "success_rate"},
    {"train_final_episode_return", "episode_return_mean"},
};

bool file_exists(const fs::path& path) {
  std::error_code error;
  return fs::exists(path, error);
}

std::string axis_column(const std::string& key, const h5::Table& table) {
  std::string name = key;
  for (char& c : name) {
    if (c == '.') c = '_';
  }
  return table.find_column(name) ? "axis_" + name : name;
}

void read_eval_metrics(const h5::File& file, std::vector<double*>& out) {
  if (!h5::exists(file, "eval/summary")) return;
  const h5::Group summary = h5::open_group(file, "eval/summary");
  for (size_t m = 0; m < std::size(kEvalMetrics); ++m) {
    if (h5::has_attr(summary, kEvalMetrics[m].attribute)) {
      *out[m] = h5::read_double_attr(summary, kEvalMetrics[m].attribute);
    }
  }
}

void read_curve_metrics(const h5::File& file, std::vector<double*>& out) {
  if (!h5::exists(file, "train/curve")) return;
  const hsize_t rows = h5::table_rows(file, "train/curve");
  *out[0] = static_cast<double>(rows);
  if (rows == 0) return;
  const auto fields = h5::table_fields(file, "train/curve");
  for (size_t m = 1; m < std::size(kCurveMetrics); ++m) {
    const std::string field = kCurveMetrics[m].field;
    if (std::find(fields.begin(), fields.end(), field) == fields.end()) continue;
    *out[m] = h5::read_column<double>(file, "train/curve", field).back();
  }
}

}  // namespace

fs::path summary_path(const fs::path& folder) { return folder / "sweep.h5"; }

h5::Table summary_table(const std::vector<SweepCell>& cells, const SweepSpec& spec) {
  h5::Table table;
  auto& index = table.add_column<int64_t>("index");
  auto& key = table.add_column<std::string>("key");
  auto& status = table.add_column<std::string>("status");
  auto& file_name = table.add_column<std::string>("file");
  auto& algorithm = table.add_column<std::string>("algorithm");
  auto& kind = table.add_column<std::string>("kind");
  auto& fleet = table.add_column<int64_t>("fleet_size");
  auto& arrival = table.add_column<double>("arrival_rate");
  auto& seed = table.add_column<int64_t>("seed");
  std::vector<std::vector<std::string>*> axes;
  for (const Axis& axis : spec.extra) {
    axes.push_back(&table.add_column<std::string>(axis_column(axis.key, table)));
  }
  std::vector<std::vector<double>*> eval_columns, curve_columns;
  for (const EvalMetric& m : kEvalMetrics) {
    eval_columns.push_back(&table.add_column<double>(m.column));
  }
  for (const CurveMetric& m : kCurveMetrics) {
    curve_columns.push_back(&table.add_column<double>(m.column));
  }

  for (const SweepCell& cell : cells) {
    index.push_back(static_cast<int64_t>(cell.index));
    key.push_back(cell.key);
    file_name.push_back(cell.path.filename().string());
    algorithm.push_back(cell.algorithm);
    kind.push_back(cell.kind == CellKind::kLearning ? "learning" : "heuristic");
    fleet.push_back(cell.fleet_size);
    arrival.push_back(cell.arrival_rate);
    seed.push_back(cell.seed);
    for (size_t a = 0; a < axes.size(); ++a) axes[a]->push_back(cell.extra[a].second);
    std::vector<double*> eval_values, curve_values;
    for (auto* column : eval_columns) eval_values.push_back(&column->emplace_back(kMissing));
    for (auto* column : curve_columns) curve_values.push_back(&column->emplace_back(kMissing));

    CellState state = CellState::kTodo;
    if (file_exists(cell.path)) {
      // One damaged file (another shard's, or one --overwrite is about to replace) must
      // not cost the whole summary: it is listed as unreadable, without metrics.
      try {
        const h5::File file = h5::File::open_read_only(cell.path);
        read_eval_metrics(file, eval_values);
        read_curve_metrics(file, curve_values);
        state = CellState::kDone;
      } catch (const std::exception&) {
        for (double* v : eval_values) *v = kMissing;
        for (double* v : curve_values) *v = kMissing;
        status.push_back("unreadable");
        continue;
      }
    } else if (cell.kind == CellKind::kLearning) {
      const int64_t iteration = checkpoint_iteration(cell.path);
      if (iteration >= 0) {
        state = CellState::kResumable;
        *curve_values[0] = static_cast<double>(iteration);
      }
    }
    status.push_back(state_name(state));
  }
  return table;
}

void write_summary(const fs::path& folder, const h5::Table& table, const RunMetadata& metadata) {
  std::error_code error;
  fs::create_directories(folder, error);
  const fs::path final_path = summary_path(folder);
  fs::path partial = final_path;
  partial += "." + std::to_string(::getpid()) + ".partial";
  try {
    h5::File file = h5::File::create(partial);
    write_run_metadata(file, metadata);
    h5::write_int_attr(file, "cells", static_cast<int64_t>(table.num_rows()));
    h5::write_table(file, kSummaryTable, table);
    file.close();
  } catch (...) {
    fs::remove(partial, error);
    throw;
  }
  h5::commit_partial(partial, final_path);
}

void check_manifest(const fs::path& folder, const config::Config& base) {
  const fs::path path = summary_path(folder);
  if (!file_exists(path)) return;
  std::string stored;
  try {
    const h5::File file = h5::File::open_read_only(path);
    if (!h5::exists(file, kSummaryTable)) throw RunError("it has no /cells table");
    stored = h5::read_string_attr(file, "config");
  } catch (const RunError& e) {
    throw UsageError("'" + path.string() + "' is not the summary of a sweep (" + e.what() +
                     "); move it away or pass --overwrite");
  }
  const auto difference = stored_difference(stored, base, path.string());
  if (difference) throw UsageError(mismatch_message(path.string(), *difference));
}

}  // namespace uavmarl::sweep
