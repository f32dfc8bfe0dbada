// results/plot_sweep.py end to end, as results.md promises: on a tiny sweep made by the real
// binary it draws every figure as a PNG and writes a markdown table whose rows carry the
// numbers of the cell files' /eval/summary (read back here through the HDF5 API); it skips
// sweep.h5 and unfinished files, and refuses, with exit code 2 and the file's name, a folder
// without result files or with an unreadable one.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::ScratchDir;

const std::string kSource = UAVMARL_SOURCE_DIR;
const std::string kTinyWorld = "--config " + kSource + "/tests/algorithms/data/tiny.ini " +
                               "--scenario " + kSource + "/tests/algorithms/data/tiny_scenario.csv";
const std::string kExperiment = "results/tiny";  // where --run.experiment tiny writes

// Like test::run_uavmarl, for the Python script: Debian's interpreter, which has h5py.
CommandResult run_plot_sweep(const std::string& arguments, const std::string& directory) {
  const std::string command = "cd '" + directory + "' && /usr/bin/python3 '" + kSource +
                              "/results/plot_sweep.py' " + arguments + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("popen failed: " + command);
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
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
  std::string algorithm;
  int fleet = 0;
  std::vector<std::string> files;  // relative to the sweep folder
};

// The sweep, made once for the suite: heuristics at fleet 2 and 3, random with two seeds.
class PlotSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sweep_ = std::make_unique<ScratchDir>();
    cells_ = {{"greedy", 2, {"greedy-n2-l0.2-s0.h5"}},
              {"greedy", 3, {"greedy-n3-l0.2-s0.h5"}},
              {"random", 2, {"random-n2-l0.2-s0.h5", "random-n2-l0.2-s1.h5"}},
              {"random", 3, {"random-n3-l0.2-s0.h5", "random-n3-l0.2-s1.h5"}}};
    for (const auto& cell : cells_) {
      for (size_t seed = 0; seed < cell.files.size(); ++seed) {
        const auto r =
            test::run_uavmarl("eval " + kTinyWorld + " --policy " + cell.algorithm + " --fleet " +
                                  std::to_string(cell.fleet) + " --seed " + std::to_string(seed) +
                                  " --episodes 5 --run.experiment tiny --quiet",
                              sweep_->path());
        ASSERT_EQ(r.exit_code, 0) << r.output;
      }
    }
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

// The mean over a cell's seeds of a metric of their /eval/summary.
double summary_mean(const std::string& folder, const Cell& cell, const std::string& metric) {
  double sum = 0.0;
  for (const auto& name : cell.files) {
    auto file = h5::File::open_read_only(folder + "/" + name);
    sum += h5::read_double_attr(h5::open_group(file, "eval/summary"), metric + "_mean");
  }
  return sum / static_cast<double>(cell.files.size());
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
  EXPECT_NE(r.output.find("read 6 result files"), std::string::npos) << r.output;
  for (const char* name : {"mission_time.png", "success_rate.png", "table.md"}) {
    EXPECT_NE(r.output.find("wrote " + out + "/" + name), std::string::npos) << r.output;
  }
  for (const char* name : {"mission_time.png", "success_rate.png"})
    expect_png_figure(out + "/" + name);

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
      const std::string mean = fixed(summary_mean(folder(), cell, metric), digits);
      EXPECT_NE(row.find("| " + mean + " ["), std::string::npos) << metric << ": " << row;
    }
  }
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
