// results/plot_train.py end to end: on a tiny PPO run made by the real binary it draws the
// return split by reward row and the learner diagnostics as PNGs into --out (or next to
// the file) and prints their paths; a missing, non-HDF5 or curve-less file exits 2 with
// its name and draws nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/io/file.h"
#include "core/io/table_io.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::ScratchDir;

// PPO on the tiny world: 6 iterations of 500 environment steps, well under a second.
const std::string kTinyPpo =
    " --algo ppo --ppo.hidden 32,32 --ppo.num_epochs 2 --ppo.train_batch_size 500 "
    "--train.workers 2 --train.envs_per_worker 2 --train.env_steps 3000 --episodes 5 --quiet";

// Debian's interpreter, which has h5py.
CommandResult run_plot_train(const std::string& arguments, const std::string& directory) {
  return test::run_results_script("plot_train.py", arguments, directory);
}

size_t file_size_or_zero(const std::string& path) {
  return fs::exists(path) ? static_cast<size_t>(fs::file_size(path)) : 0;
}

std::string first_bytes(const std::string& path, size_t count) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(count, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(count));
  bytes.resize(static_cast<size_t>(in.gcount()));
  return bytes;
}

class PlotTrain : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<ScratchDir>();
    const auto r =
        test::run_uavmarl("train " + test::kTinyWorld + kTinyPpo + " --out ppo.h5", dir_->path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::unique_ptr<ScratchDir> dir_;
};

std::unique_ptr<ScratchDir> PlotTrain::dir_;

TEST_F(PlotTrain, DrawsTheRewardSplitAndTheLearnerPanelOfAPpoRun) {
  // The columns the figures draw are there to be drawn.
  auto file = h5::File::open_read_only(dir_->file("ppo.h5"));
  const auto fields = h5::table_fields(file, "train/curve");
  for (const char* field : {"agent_steps", "episode_return_mean", "reward_delivery_mean",
                            "reward_move_cost_mean", "approx_kl", "explained_variance"}) {
    EXPECT_NE(std::find(fields.begin(), fields.end(), field), fields.end()) << field;
  }

  const std::string out = dir_->file("figures");
  const auto r = run_plot_train("ppo.h5 --out '" + out + "'", dir_->path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"ppo-reward-split.png", "ppo-learner.png"}) {
    const std::string path = out + "/" + name;
    EXPECT_NE(r.output.find("wrote " + path), std::string::npos) << r.output;
    EXPECT_GT(file_size_or_zero(path), 10'000u) << path;
    EXPECT_EQ(first_bytes(path, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
  }
}

TEST_F(PlotTrain, WritesNextToTheFileWithoutOut) {
  const auto r = run_plot_train("'" + dir_->file("ppo.h5") + "'", ".");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(file_size_or_zero(dir_->file("ppo-reward-split.png")), 0u) << r.output;
  EXPECT_GT(file_size_or_zero(dir_->file("ppo-learner.png")), 0u) << r.output;
}

TEST(PlotTrainRefuses, AMissingFile) {
  const ScratchDir dir;
  const auto r = run_plot_train("none.h5 --out figures", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("none.h5"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("figures")));
}

TEST(PlotTrainRefuses, AFileThatIsNotHdf5) {
  const ScratchDir dir;
  dir.write("bad.h5", "not HDF5");
  const auto r = run_plot_train("bad.h5 --out figures", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.h5"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("figures")));
}

TEST(PlotTrainRefuses, AnEvalFileWithoutALearningCurve) {
  const ScratchDir dir;
  const auto made = test::run_uavmarl(
      "eval " + test::kTinyWorld + " --policy greedy --episodes 2 --quiet --out greedy.h5",
      dir.path());
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const auto r = run_plot_train("greedy.h5 --out figures", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/train/curve"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("figures")));
}

}  // namespace
}  // namespace uavmarl
