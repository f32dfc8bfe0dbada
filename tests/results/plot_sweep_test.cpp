// results/plot_sweep.py end to end, as results/README.md promises: on a tiny sweep made by the real
// binary it draws every figure as a PNG and writes a markdown table whose rows carry the
// numbers of the cell files' /eval/summary (read back here through the HDF5 API); it skips
// sweep.h5 and unfinished files, and refuses, with exit code 2 and the file's name, a folder
// without result files or with an unreadable one.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::ScratchDir;

using test::kTinyWorld;
const std::string kExperiment = "results/tiny";  // where --run.experiment tiny writes
// PPO on the tiny world: 6 iterations of 500 environment steps, well under a second.
const std::string kTinyPpo =
    "--ppo.hidden 32,32 --ppo.num_epochs 2 --ppo.train_batch_size 500 "
    "--train.workers 2 --train.envs_per_worker 2 --train.env_steps 3000";

// Like test::run_uavmarl, for the Python script: Debian's interpreter, which has h5py.
CommandResult run_plot_sweep(const std::string& arguments, const std::string& directory) {
  return test::run_results_script("plot_sweep.py", arguments, directory);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fixed(double value, int digits) {
  std::array<char, 64> text{};
  std::snprintf(text.data(), text.size(), "%.*f", digits, value);
  return text.data();
}

// One row of the expected table: a cell (algorithm x fleet) and the files of its seeds.
struct Cell {
  std::string command;  // train or eval
  std::string algorithm;
  int fleet = 0;
  std::vector<std::string> files;  // relative to the sweep folder, seed 0, 1, ...
};

// The sweep, made once for the suite by `uavmarl sweep`: PPO and the heuristics at fleet 2
// and 3 with two seeds each (a band, a mean over seeds), plus one more fleet size with one
// seed (the file's own interval) from a second sweep into the same kind of folder.
class PlotSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sweep_ = std::make_unique<ScratchDir>();
    const auto seeds = [](const std::string& algorithm, int fleet) {
      const std::string stem = algorithm + "-n" + std::to_string(fleet) + "-l0.2-s";
      return std::vector<std::string>{stem + "0.h5", stem + "1.h5"};
    };
    cells_ = {{"train", "ppo", 2, seeds("ppo", 2)},      {"train", "ppo", 3, seeds("ppo", 3)},
              {"eval", "greedy", 2, seeds("greedy", 2)}, {"eval", "greedy", 3, seeds("greedy", 3)},
              {"eval", "random", 2, seeds("random", 2)}, {"eval", "random", 3, seeds("random", 3)}};
    const auto r = test::run_uavmarl("sweep --algo ppo,greedy,random --fleet 2,3 --seeds 0,1 " +
                                         kTinyWorld + " " + kTinyPpo +
                                         " --episodes 5 --run.experiment tiny --threads 2 --quiet",
                                     sweep_->path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // A one-seed cell: its interval is the file's own.
    const auto single =
        test::run_uavmarl("eval " + kTinyWorld + " --policy greedy --fleet 4 --episodes 5 --out " +
                              kExperiment + "/greedy-n4-l0.2-s0.h5 --quiet",
                          sweep_->path());
    ASSERT_EQ(single.exit_code, 0) << single.output;
    cells_.push_back({"eval", "greedy", 4, {"greedy-n4-l0.2-s0.h5"}});
    // Not cell files: the script must not read them (they would not open).
    for (const char* name : {"sweep.h5", "ppo-n2-l0.2-s0.h5.partial", "ppo-n2-l0.2-s0.h5.ckpt"}) {
      sweep_->write(kExperiment + "/" + name, "not HDF5");
    }
  }
  static void TearDownTestSuite() { sweep_.reset(); }

  static std::string folder() { return sweep_->file(kExperiment); }

  static std::unique_ptr<ScratchDir> sweep_;
  static std::vector<Cell> cells_;
};

std::unique_ptr<ScratchDir> PlotSweep::sweep_;
std::vector<Cell> PlotSweep::cells_;

// The table's numbers for a metric, read from the cell files: the mean over seeds and its
// 95% interval, the file's own for one seed, Student's t over the seeds' means for two.
struct Interval {
  double mean = 0.0, low = 0.0, high = 0.0;
};

Interval expected_interval(const std::string& folder, const Cell& cell, const std::string& metric) {
  std::vector<Interval> seeds;
  for (const auto& name : cell.files) {
    auto file = h5::File::open_read_only(folder + "/" + name);
    const auto summary = h5::open_group(file, "eval/summary");
    seeds.push_back({h5::read_double_attr(summary, metric + "_mean"),
                     h5::read_double_attr(summary, metric + "_ci95_low"),
                     h5::read_double_attr(summary, metric + "_ci95_high")});
  }
  if (seeds.size() == 1) return seeds[0];
  EXPECT_EQ(seeds.size(), 2u) << "the test knows t for one degree of freedom only";
  const double mean = (seeds[0].mean + seeds[1].mean) / 2.0;
  const double standard_error = std::abs(seeds[0].mean - seeds[1].mean) / 2.0;
  const double t975 = 12.706;  // Student's t, 1 degree of freedom
  return {mean, mean - t975 * standard_error, mean + t975 * standard_error};
}

// The mean over a cell's seeds of the last wall_s of their learning curves.
double expected_training_s(const std::string& folder, const Cell& cell) {
  double sum = 0.0;
  for (const auto& name : cell.files) {
    auto file = h5::File::open_read_only(folder + "/" + name);
    sum += h5::read_column<double>(file, "train/curve", "wall_s").back();
  }
  return sum / static_cast<double>(cell.files.size());
}

// "MEAN [LOW, HIGH]" in the table row, found by its mean as printed.
std::optional<Interval> interval_in(const std::string& row, const std::string& mean_text) {
  const auto at = row.find("| " + mean_text + " [");
  if (at == std::string::npos) return std::nullopt;
  Interval interval;
  if (std::sscanf(row.c_str() + at, "| %lf [%lf, %lf]", &interval.mean, &interval.low,
                  &interval.high) != 3) {
    return std::nullopt;
  }
  return interval;
}

// The table line that starts with `prefix`, or "" when there is none.
std::string table_row(const std::string& table, const std::string& prefix) {
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with(prefix)) return line;
  }
  return "";
}

uint32_t big_endian(const std::string& bytes, size_t at) {
  uint32_t value = 0;
  for (size_t k = 0; k < 4; ++k) value = (value << 8) | static_cast<unsigned char>(bytes[at + k]);
  return value;
}

// A PNG file: its signature, then an IHDR chunk whose width and height make a readable figure.
void expect_png_figure(const std::string& path) {
  ASSERT_TRUE(fs::exists(path)) << path;
  const std::string bytes = read_text(path);
  ASSERT_GT(bytes.size(), 24u) << path;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
  EXPECT_EQ(bytes.substr(12, 4), "IHDR") << path;
  EXPECT_GE(big_endian(bytes, 16), 600u) << path << ": width in pixels";
  EXPECT_GE(big_endian(bytes, 20), 400u) << path << ": height in pixels";
  EXPECT_GT(bytes.size(), 10'000u) << path << ": too small to hold a drawn figure";
  EXPECT_LT(bytes.size(), 2'000'000u) << path;
}

// Without --out, into FOLDER/figures.
TEST_F(PlotSweep, DrawsEveryFigureAndATableRowPerCellWithTheSummaryNumbers) {
  const auto r = run_plot_sweep("'" + folder() + "'", ".");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string out = folder() + "/figures";
  size_t files = 0;
  for (const auto& cell : cells_) files += cell.files.size();
  EXPECT_NE(r.output.find("read " + std::to_string(files) + " result files"), std::string::npos)
      << r.output;
  const std::vector<std::string> figures = {"training_time.png", "learning_curves.png",
                                            "mission_time.png", "success_rate.png"};
  for (const auto& name : figures) {
    EXPECT_NE(r.output.find("wrote " + out + "/" + name), std::string::npos) << r.output;
    expect_png_figure(out + "/" + name);
  }
  EXPECT_NE(r.output.find("wrote " + out + "/table.md"), std::string::npos) << r.output;

  const std::string table = read_text(out + "/table.md");
  for (const auto& cell : cells_) {
    // algorithm | fleet | arrival rate | seeds | episodes
    const std::string key = "| " + cell.algorithm + " | " + std::to_string(cell.fleet) +
                            " | 0.2 | " + std::to_string(cell.files.size()) + " | " +
                            std::to_string(5 * cell.files.size()) + " |";
    const std::string row = table_row(table, key);
    ASSERT_FALSE(row.empty()) << key << " in\n" << table;
    for (const auto& [metric, digits] :
         {std::pair{"success", 3}, {"mission_time_s", 1}, {"episode_return", 2}}) {
      const Interval expected = expected_interval(folder(), cell, metric);
      const auto shown = interval_in(row, fixed(expected.mean, digits));
      ASSERT_TRUE(shown.has_value())
          << metric << " " << fixed(expected.mean, digits) << ": " << row;
      const double rounding = 0.51 * std::pow(10.0, -digits);
      EXPECT_NEAR(shown->low, expected.low, rounding) << metric << ": " << row;
      EXPECT_NEAR(shown->high, expected.high, rounding) << metric << ": " << row;
    }
    const std::string training =
        cell.command == "train" ? fixed(expected_training_s(folder(), cell), 2) : "–";
    EXPECT_TRUE(row.ends_with("| " + training + " |"))
        << "training time " << training << ": " << row;
  }
  size_t rows = 0;
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    rows += line.starts_with("| ") && !line.starts_with("| algorithm");
  }
  EXPECT_EQ(rows, cells_.size()) << table;
}

// A swept key is a column of its own, never averaged away: with `--axis ppo.lr=1e-3,3e-4`
// and two seeds, each learning rate has its own row of two seeds (issue 23 found one row per
// fleet and rate saying "seeds 2" for four runs), and the series' labels name the rate.
TEST(PlotSweepAxes, KeepEverySweptAxisAsAColumn) {
  ScratchDir dir;
  const auto r = test::run_uavmarl(
      "sweep --algo ppo --fleet 2 --seeds 0,1 --axis ppo.lr=1e-3,3e-4 " + kTinyWorld + " " +
          kTinyPpo + " --episodes 5 --run.experiment lr --threads 2 --quiet",
      dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto plot = run_plot_sweep("results/lr", dir.path());
  ASSERT_EQ(plot.exit_code, 0) << plot.output;
  EXPECT_NE(plot.output.find("swept axes (a column each, never averaged over): ppo.lr"),
            std::string::npos)
      << plot.output;
  const std::string table = read_text(dir.file("results/lr/figures/table.md"));
  EXPECT_NE(table.find("| algorithm | fleet | arrival rate | ppo.lr | seeds | episodes |"),
            std::string::npos)
      << table;
  std::vector<std::string> rows;
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("| ppo | 2 | 0.2 | ")) rows.push_back(line);
  }
  ASSERT_EQ(rows.size(), 2u) << table;
  std::set<std::string> rates;
  for (const auto& row : rows) {
    // algorithm | fleet | rate | ppo.lr | seeds 2 | episodes 10
    const std::string after = row.substr(std::string("| ppo | 2 | 0.2 | ").size());
    rates.insert(after.substr(0, after.find(' ')));
    EXPECT_NE(row.find(" | 2 | 10 | "), std::string::npos) << row;
  }
  EXPECT_EQ(rates.size(), 2u) << table;
}

TEST(PlotSweepRefuses, AFolderWithoutResultFiles) {
  const ScratchDir empty;
  empty.write("sweep.h5", "not HDF5");
  empty.write("greedy-n2-l0.2-s0.h5.partial", "");
  const auto r =
      run_plot_sweep("'" + empty.path() + "' --out '" + empty.file("figures") + "'", ".");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no result files"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(empty.file("figures")));
}

TEST(PlotSweepRefuses, AFolderWithUnreadableFilesAndNamesThem) {
  const ScratchDir dir;
  dir.write("greedy-n2-l0.2-s0.h5", "not HDF5");
  dir.write("greedy-n3-l0.2-s0.h5", "");
  const auto r = run_plot_sweep("'" + dir.path() + "' --out '" + dir.file("figures") + "'", ".");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unreadable"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(dir.file("greedy-n2-l0.2-s0.h5")), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(dir.file("greedy-n3-l0.2-s0.h5")), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("figures/table.md")));
}

}  // namespace
}  // namespace uavmarl
