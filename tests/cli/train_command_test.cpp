// `uavmarl train` as a batch job sees it: checkpoints every train.checkpoint_every
// iterations, --resume after SIGINT, SIGTERM or SIGKILL giving the bits an uninterrupted
// run gives, and the refusals that keep earlier work safe (a finished run, a changed
// configuration, a rerun over an interrupted one, a damaged checkpoint, a loss gone NaN).
#include <gtest/gtest.h>

#include <signal.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "core/run/train_job.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/background_run.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

using test::kTinyWorld;
// 40 iterations of 500 environment steps, a checkpoint every 2.
const std::string kRun = kTinyWorld +
                         " --algo ppo --ppo.hidden 32,32 --ppo.num_epochs 2 "
                         "--ppo.train_batch_size 500 --train.workers 2 --train.envs_per_worker 2 "
                         "--train.env_steps 20000 --train.checkpoint_every 2 --episodes 20 "
                         "--seed 3 --quiet";

// Every column but the wall-clock ones, bit for bit, and the final weights and evaluation.
void expect_same_run(const std::string& a_path, const std::string& b_path) {
  auto a = h5::File::open_read_only(a_path);
  auto b = h5::File::open_read_only(b_path);
  const auto fields = h5::table_fields(a, "train/curve");
  ASSERT_EQ(fields, h5::table_fields(b, "train/curve"));
  for (const auto& field : fields) {
    if (field == "wall_s" || field == "samples_per_s") continue;
    const auto x = h5::read_column<double>(a, "train/curve", field);
    const auto y = h5::read_column<double>(b, "train/curve", field);
    ASSERT_EQ(x.size(), y.size()) << field;
    for (size_t k = 0; k < x.size(); ++k) {
      EXPECT_EQ(std::memcmp(&x[k], &y[k], sizeof(double)), 0) << field << " row " << k;
    }
  }
  for (const char* tensor : {"actor/0/weight", "actor/2/bias", "critic/1/weight"}) {
    const std::string path = std::string("train/checkpoint/parameters/") + tensor;
    const auto x = h5::read_array<float>(a, path).data;
    const auto y = h5::read_array<float>(b, path).data;
    ASSERT_EQ(x.size(), y.size()) << tensor;
    EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(float)), 0) << tensor;
  }
  for (const char* field : {"episode_return", "mission_time_s", "energy_wh"}) {
    EXPECT_EQ(h5::read_column<double>(a, "eval/episodes", field),
              h5::read_column<double>(b, "eval/episodes", field))
        << field;
  }
}

class TrainResume : public ::testing::TestWithParam<int> {};

TEST_P(TrainResume, AfterASignalGivesTheBitsOfAnUninterruptedRun) {
  const int signal = GetParam();
  test::ScratchDir dir;
  const auto whole = test::run_uavmarl("train " + kRun + " --out whole.h5", dir.path());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  {
    test::BackgroundRun run("train " + kRun + " --out cut.h5 --threads 2", dir.path());
    ASSERT_TRUE(run.wait_until([&] { return checkpoint_iteration(dir.file("cut.h5")) >= 6; }, 60s))
        << "the run ended before its 6th iteration's checkpoint";
    const int code = run.signal_and_wait(signal);
    EXPECT_EQ(code, signal == SIGKILL ? 128 + SIGKILL : 130);
  }
  ASSERT_FALSE(fs::exists(dir.file("cut.h5")));
  const int64_t at = checkpoint_iteration(dir.file("cut.h5"));
  ASSERT_GE(at, 6);
  ASSERT_LT(at, 40) << "the signal came too late to test anything";

  // Same thread count or not, the resumed run continues the same computation.
  const auto resumed = test::run_uavmarl("train --resume cut.h5 --threads 1 --quiet", dir.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resumed at iteration"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.file("cut.h5.ckpt")));
  EXPECT_FALSE(fs::exists(dir.file("cut.h5.partial")));
  expect_same_run(dir.file("whole.h5"), dir.file("cut.h5"));

  // A finished run cannot be resumed, and the finished file is left as it was.
  const auto again = test::run_uavmarl("train --resume cut.h5", dir.path());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find("finished run"), std::string::npos) << again.output;
  expect_same_run(dir.file("whole.h5"), dir.file("cut.h5"));
}

INSTANTIATE_TEST_SUITE_P(Signals, TrainResume, ::testing::Values(SIGINT, SIGTERM, SIGKILL),
                         [](const auto& info) {
                           return std::string(info.param == SIGINT    ? "Sigint"
                                              : info.param == SIGTERM ? "Sigterm"
                                                                      : "Sigkill");
                         });

// The normalisers' running moments are learner state too: with ppo.obs_normalize and
// ppo.vf_normalize a resumed run still gives the uninterrupted run's bits.
TEST(TrainResumeWithNormalisers, GivesTheBitsOfAnUninterruptedRun) {
  const std::string run_args = kRun + " --ppo.obs_normalize --ppo.vf_normalize";
  test::ScratchDir dir;
  const auto whole = test::run_uavmarl("train " + run_args + " --out whole.h5", dir.path());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  {
    test::BackgroundRun run("train " + run_args + " --out cut.h5 --threads 2", dir.path());
    ASSERT_TRUE(run.wait_until([&] { return checkpoint_iteration(dir.file("cut.h5")) >= 6; }, 60s))
        << "the run ended before its 6th iteration's checkpoint";
    EXPECT_EQ(run.signal_and_wait(SIGINT), 130);
  }
  const int64_t at = checkpoint_iteration(dir.file("cut.h5"));
  ASSERT_GE(at, 6);
  ASSERT_LT(at, 40) << "the signal came too late to test anything";
  const auto resumed = test::run_uavmarl("train --resume cut.h5 --threads 1 --quiet", dir.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expect_same_run(dir.file("whole.h5"), dir.file("cut.h5"));
}

TEST(TrainCommand, CheckpointsEveryNIterationsIntoTheirOwnFile) {
  test::ScratchDir dir;
  {
    test::BackgroundRun run("train " + kRun + " --out run.h5", dir.path());
    ASSERT_TRUE(run.wait_until([&] { return checkpoint_iteration(dir.file("run.h5")) >= 4; }, 60s));
    EXPECT_EQ(run.signal_and_wait(SIGINT), 130);
  }
  auto checkpoint = h5::File::open_read_only(dir.file("run.h5.ckpt"));
  const int64_t at =
      h5::read_int_attr(h5::open_group(checkpoint, "train/checkpoint/loop"), "iteration");
  EXPECT_EQ(h5::table_rows(checkpoint, "train/curve"), static_cast<hsize_t>(at));
  EXPECT_TRUE(h5::exists(checkpoint, "train/checkpoint/parameters/actor/0/weight"));
  EXPECT_TRUE(h5::exists(checkpoint, "train/checkpoint/adam"));
  EXPECT_TRUE(h5::exists(checkpoint, "train/checkpoint/sampler/envs"));
  EXPECT_EQ(h5::read_string_attr(checkpoint, "algorithm"), "ppo");
  // The live file keeps every row and, after an interrupt, the same checkpoint.
  auto live = h5::File::open_read_only(dir.file("run.h5.partial"));
  EXPECT_EQ(h5::table_rows(live, "train/curve"), static_cast<hsize_t>(at));
  EXPECT_EQ(h5::read_int_attr(h5::open_group(live, "train/checkpoint/loop"), "iteration"), at);
}

TEST(TrainCommand, RefusesToThrowAwayOrMisuseAnInterruptedRun) {
  test::ScratchDir dir;
  {
    test::BackgroundRun run("train " + kRun + " --out run.h5", dir.path());
    ASSERT_TRUE(run.wait_until([&] { return checkpoint_iteration(dir.file("run.h5")) >= 2; }, 60s));
    run.signal_and_wait(SIGKILL);
  }
  const int64_t at = checkpoint_iteration(dir.file("run.h5"));
  // Rerunning the command would replace the partial run: refused, pointing at --resume.
  const auto rerun = test::run_uavmarl("train " + kRun + " --out run.h5", dir.path());
  EXPECT_EQ(rerun.exit_code, 2);
  EXPECT_NE(rerun.output.find("--resume"), std::string::npos) << rerun.output;
  EXPECT_EQ(checkpoint_iteration(dir.file("run.h5")), at);
  // The configuration of a resumed run is its own.
  const auto changed = test::run_uavmarl("train --resume run.h5 --fleet 3", dir.path());
  EXPECT_EQ(changed.exit_code, 2);
  EXPECT_NE(changed.output.find("--fleet.size cannot be changed"), std::string::npos)
      << changed.output;
  const auto nothing = test::run_uavmarl("train --resume other.h5", dir.path());
  EXPECT_EQ(nothing.exit_code, 2);
  EXPECT_NE(nothing.output.find("no checkpoint"), std::string::npos) << nothing.output;
  // A damaged checkpoint is named, and stays for a human to look at.
  fs::copy_file(dir.file("run.h5.ckpt"), dir.file("good.ckpt"));
  fs::resize_file(dir.file("run.h5.ckpt"), 2048);
  const auto damaged = test::run_uavmarl("train --resume run.h5.ckpt --quiet", dir.path());
  EXPECT_EQ(damaged.exit_code, 2);
  EXPECT_NE(damaged.output.find("run.h5.ckpt"), std::string::npos) << damaged.output;
  EXPECT_TRUE(fs::exists(dir.file("run.h5.ckpt")));
  // --overwrite starts again.
  fs::rename(dir.file("good.ckpt"), dir.file("run.h5.ckpt"));
  const auto fresh = test::run_uavmarl(
      test::with_option("train " + kRun, "train.env_steps", "2000") + " --out run.h5 --overwrite",
      dir.path());
  EXPECT_EQ(fresh.exit_code, 0) << fresh.output;
  EXPECT_FALSE(fs::exists(dir.file("run.h5.ckpt")));
}

TEST(TrainCommand, NonFiniteLossStopsAndKeepsTheLastGoodCheckpoint) {
  test::ScratchDir dir;
  // A learning rate beyond float range turns the weights into inf and NaN at the first update.
  const auto r = test::run_uavmarl("train " + kRun + " --ppo.lr 1e300 --out nan.h5", dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("non-finite"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("nan.h5")));
  ASSERT_TRUE(fs::exists(dir.file("nan.h5.ckpt")));
  ASSERT_TRUE(fs::exists(dir.file("nan.h5.partial")));
  auto checkpoint = h5::File::open_read_only(dir.file("nan.h5.ckpt"));
  const auto weights =
      h5::read_array<float>(checkpoint, "train/checkpoint/parameters/actor/0/weight").data;
  for (float w : weights) ASSERT_TRUE(std::isfinite(w));
  auto live = h5::File::open_read_only(dir.file("nan.h5.partial"));
  const auto losses = h5::read_column<double>(live, "train/curve", "policy_loss");
  ASSERT_FALSE(losses.empty());
  EXPECT_FALSE(std::isfinite(losses.back()));
  EXPECT_LT(checkpoint_iteration(dir.file("nan.h5")), static_cast<int64_t>(losses.size()));
}

}  // namespace
}  // namespace uavmarl
