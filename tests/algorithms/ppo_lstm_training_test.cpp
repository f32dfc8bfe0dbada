// ppo-lstm on the tiny world beyond what every learner must do (learning_test.cpp, where
// its settings are explained): its checkpoint refused for another fleet, its value-target
// normalisation, a checkpoint from before that, bad keys.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::kTinyWorld;
const std::string kTinyLstm =
    " --algo ppo-lstm --ppo_lstm.lr 1e-3 --ppo_lstm.hidden 32 --ppo_lstm.cell_size "
    "16 "
    "--ppo_lstm.num_epochs 8 --ppo_lstm.train_batch_size 2000 "
    "--train.workers 4 --quiet --seed 5";

double summary(const std::string& path, const std::string& attr) {
  auto file = h5::File::open_read_only(path);
  return h5::read_double_attr(h5::open_group(file, "eval/summary"), attr);
}

// Another fleet size changes the observation: a checkpoint is refused, naming the key.
TEST(PpoLstmCheckpoint, OfAnotherFleetSizeIsRefused) {
  test::ScratchDir dir;
  const auto trained = test::run_uavmarl(
      "train " + kTinyWorld + kTinyLstm + " --train.env_steps 2000 --episodes 2 --out lstm.h5",
      dir.path());
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  const auto other_fleet = test::run_uavmarl(
      "eval --checkpoint lstm.h5 " + kTinyWorld + " --fleet 3 --quiet --out x.h5", dir.path());
  EXPECT_EQ(other_fleet.exit_code, 2);
  EXPECT_NE(other_fleet.output.find("fleet.size = 2 (here: 3)"), std::string::npos)
      << other_fleet.output;
}

// ppo_lstm.vf_normalize (on by default): on, the checkpoint keeps the value targets'
// running moments over every agent step, its curve has the same bits with 1 and 2 threads,
// and `eval --checkpoint` repeats its final evaluation; off, no moments and another run.
TEST(PpoLstmLearning, VfNormalizeKeepsRunningMomentsOnlyWhenOn) {
  test::ScratchDir dir;
  const std::string tiny = kTinyWorld + kTinyLstm + " --train.env_steps 4000 --episodes 5";
  test::train_on_one_and_two_threads(dir, tiny);
  test::expect_same_curve_bits(dir, 2);
  const auto plain = test::run_uavmarl(
      "train " + tiny + " --ppo_lstm.vf_normalize false --out plain.h5", dir.path());
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  auto on = h5::File::open_read_only(dir.file("t1.h5"));
  auto off = h5::File::open_read_only(dir.file("plain.h5"));
  EXPECT_EQ(h5::read_double_attr(h5::open_group(on, "train/checkpoint"), "value_norm_count"),
            4000.0 * 2);  // agent steps: 2 UAVs
  EXPECT_FALSE(h5::has_attr(h5::open_group(off, "train/checkpoint"), "value_norm_count"));
  EXPECT_NE(summary(dir.file("t1.h5"), "episode_return_mean"),
            summary(dir.file("plain.h5"), "episode_return_mean"));
  test::expect_checkpoint_repeats_its_evaluation(dir, "t1.h5", 5);
}

// A checkpoint written before ppo_lstm.vf_normalize existed (no such key in its stored
// configuration, so it now reads as the default, true; no moments) loads and plays as trained.
TEST(PpoLstmLearning, CheckpointFromBeforeValueNormalisationStillLoads) {
  test::ScratchDir dir;
  const auto trained =
      test::run_uavmarl("train " + kTinyWorld + kTinyLstm +
                            " --ppo_lstm.vf_normalize false --train.env_steps 4000 "
                            "--episodes 5 --out old.h5",
                        dir.path());
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  ASSERT_TRUE(
      test::erase_stored_config_line(dir.file("old.h5"), "ppo_lstm", "vf_normalize = false\n"));
  test::expect_checkpoint_repeats_its_evaluation(dir, "old.h5", 5);
}

TEST(PpoLstmLearning, BadKeysExitTwo) {
  test::ScratchDir dir;
  for (const char* bad : {"--ppo_lstm.cell_size 0", "--ppo_lstm.max_seq_len 0"}) {
    const auto r = test::run_uavmarl(
        std::string("train --algo ppo-lstm ") + bad + " --out bad.h5 --quiet", dir.path());
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
    EXPECT_NE(r.output.find(std::string(bad).substr(2, std::string(bad).find(' ') - 2)),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad.h5")));
  }
}

}  // namespace
}  // namespace uavmarl
