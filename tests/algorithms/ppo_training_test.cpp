// PPO's own behaviour on the tiny world beyond what every learner must do (learning_test.cpp:
// it learns, and its runs repeat on any thread count): its checkpoints refused where they
// do not fit, value and observation normalisation, an interrupted run, bad keys.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstring>
#include <filesystem>

#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::kTinyWorld;
const std::string kTinyPpo =
    " --algo ppo --ppo.lr 1e-3 --ppo.hidden 64,64 --ppo.num_epochs 8 --ppo.train_batch_size 2000 "
    "--train.workers 4 --quiet --seed 5";

double summary(const std::string& path, const std::string& attr) {
  return test::eval_summary(path, attr);
}

// A checkpoint is refused, exit 2, for another fleet size (saying how to fit it), for an
// observation key that changes no size at all, from a file without one, and truncated.
TEST(PpoCheckpoint, RefusesAnotherWorldAMissingCheckpointAndATruncatedFile) {
  test::ScratchDir dir;
  const auto trained = test::run_uavmarl(
      "train " + kTinyWorld + kTinyPpo + " --train.env_steps 2000 --episodes 2 --out ppo.h5",
      dir.path());
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  const auto random = test::run_uavmarl(
      "eval " + kTinyWorld + " --policy random --episodes 2 --seed 5 --quiet --out random.h5",
      dir.path());
  ASSERT_EQ(random.exit_code, 0) << random.output;

  const auto other_fleet = test::run_uavmarl(
      "eval --checkpoint ppo.h5 " + kTinyWorld + " --fleet 3 --quiet --out x.h5", dir.path());
  EXPECT_EQ(other_fleet.exit_code, 2);
  EXPECT_NE(other_fleet.output.find("was trained with fleet.size = 2 (here: 3)"), std::string::npos)
      << other_fleet.output;
  EXPECT_NE(other_fleet.output.find("--fleet.size 2"), std::string::npos) << other_fleet.output;
  const auto other_unit = test::run_uavmarl(
      "eval --checkpoint ppo.h5 " + kTinyWorld + " --obs.offsets steps --quiet --out w.h5",
      dir.path());
  EXPECT_EQ(other_unit.exit_code, 2);
  EXPECT_NE(other_unit.output.find("obs.offsets = grid (here: steps)"), std::string::npos)
      << other_unit.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("w.h5")));
  const auto not_trained =
      test::run_uavmarl("eval --checkpoint random.h5 --quiet --out y.h5", dir.path());
  EXPECT_EQ(not_trained.exit_code, 2);
  EXPECT_NE(not_trained.output.find("no /train/checkpoint"), std::string::npos);
  std::filesystem::resize_file(dir.file("ppo.h5"), 4096);
  const auto truncated = test::run_uavmarl(
      "eval --checkpoint ppo.h5 " + kTinyWorld + " --quiet --out z.h5", dir.path());
  EXPECT_EQ(truncated.exit_code, 2);
  EXPECT_NE(truncated.output.find("ppo.h5"), std::string::npos) << truncated.output;
}

// ppo.vf_normalize (off by default, as in RLlib): on, the critic's targets are normalised
// by running moments that the checkpoint stores, and the run changes; off, none are kept.
TEST(PpoTraining, VfNormalizeKeepsRunningMomentsOnlyWhenOn) {
  test::ScratchDir dir;
  for (const char* flag : {"false", "true"}) {
    const auto r = test::run_uavmarl("train " + kTinyWorld + kTinyPpo +
                                         " --train.env_steps 4000 --episodes 5 "
                                         "--ppo.vf_normalize " +
                                         flag + " --out n_" + flag + ".h5",
                                     dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  auto off = h5::File::open_read_only(dir.file("n_false.h5"));
  auto on = h5::File::open_read_only(dir.file("n_true.h5"));
  EXPECT_FALSE(h5::has_attr(h5::open_group(off, "train/checkpoint"), "value_norm_count"));
  EXPECT_EQ(h5::read_double_attr(h5::open_group(on, "train/checkpoint"), "value_norm_count"),
            4000.0 * 2);  // agent steps: 2 UAVs
  EXPECT_NE(summary(dir.file("n_false.h5"), "episode_return_mean"),
            summary(dir.file("n_true.h5"), "episode_return_mean"));
}

// With ppo.obs_normalize the network only ever sees standardised observations, so the
// learned policy plays well only if evaluation acts through the same frozen scale: it must
// beat random by PPO's own margins.
TEST(PpoLearning, WithObservationNormalisationBeatsRandomClearly) {
  test::ScratchDir dir;
  const test::VersusRandom v =
      test::train_versus_random(dir, kTinyPpo + " --ppo.obs_normalize --train.env_steps 120000");
  EXPECT_GT(v.learned_return, v.random_return + 300.0)
      << v.learned_return << " vs " << v.random_return;
  EXPECT_GT(v.learned_success, v.random_success + 0.5)
      << v.learned_success << " vs " << v.random_success;
}

// ppo.obs_normalize: the checkpoint keeps the observations' moments (one per feature, over
// every UAV step sampled), and `eval --checkpoint` acts through them: it repeats the run's
// own final evaluation exactly. Two threads give the same curve bits as one.
TEST(PpoTraining, ObsNormalizeKeepsMomentsThatEvaluationActsThrough) {
  test::ScratchDir dir;
  test::train_on_one_and_two_threads(
      dir, kTinyWorld + kTinyPpo + " --train.env_steps 8000 --episodes 20 --ppo.obs_normalize");
  test::expect_same_curve_bits(dir, 4);
  auto file = h5::File::open_read_only(dir.file("t1.h5"));
  const auto checkpoint = h5::open_group(file, "train/checkpoint");
  EXPECT_EQ(h5::read_double_attr(checkpoint, "obs_norm_count"), 8000.0 * 2);
  const auto mean = h5::read_array<double>(checkpoint, "obs_norm_mean");
  ASSERT_EQ(mean.dims.size(), 1u);
  EXPECT_EQ(mean.dims[0], h5::read_array<double>(checkpoint, "obs_norm_m2").dims[0]);
  EXPECT_GT(mean.dims[0], 20u);  // one per observation feature
  test::expect_checkpoint_repeats_its_evaluation(dir, "t1.h5", 20);
}

}  // namespace
}  // namespace uavmarl

namespace uavmarl {
namespace {

TEST(PpoTraining, InterruptKeepsTheCurveAndACheckpointAndExits130) {
  test::ScratchDir dir;
  const std::string command = "cd '" + dir.path() + "' && timeout --preserve-status -s INT 2 '" +
                              std::string(UAVMARL_BINARY) + "' train " + kTinyWorld + kTinyPpo +
                              " --train.env_steps 50M --out run.h5 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(std::filesystem::exists(dir.file("run.h5")));  // not complete: not renamed
  ASSERT_TRUE(std::filesystem::exists(dir.file("run.h5.partial")));
  auto file = h5::File::open_read_only(dir.file("run.h5.partial"));
  const auto rows = h5::table_rows(file, "train/curve");
  EXPECT_GT(rows, 0u);
  const auto loop = h5::open_group(file, "train/checkpoint/loop");
  EXPECT_EQ(h5::read_int_attr(loop, "iteration"), static_cast<int64_t>(rows));
}

}  // namespace
}  // namespace uavmarl

namespace uavmarl {
namespace {

TEST(TrainCommand, BadInputExitsTwoAndLeavesNoFile) {
  test::ScratchDir dir;
  const struct {
    std::string arguments;
    const char* expected;
  } cases[] = {
      {"train --algo nope", "available algorithms are: "},
      {"train --algo ppo-large --ppo_large.minibatch_size 128 --ppo_large.train_batch_size 16 "
       "--fleet 2",
       "ppo_large.minibatch_size"},
      {"train --algo ppo-large --ppo_large.hidden 0", "ppo_large.hidden"},
      {"train --algo a2c --a2c.loss_reduction max", "a2c.loss_reduction"},
      {"train --algo a2c --a2c.hidden ,", "a2c.hidden"},
      {"train --ppo.minibatch_size 128 --ppo.train_batch_size 16 --fleet 2", "ppo.minibatch_size"},
      {"train --ppo.hidden 64,x", "ppo.hidden"},
      {"train --ppo.lr -1", "ppo.lr"},
      {"train --train.env_steps 0", "train.env_steps"},
  };
  for (const auto& c : cases) {
    const auto r = test::run_uavmarl(c.arguments + " --out bad.h5 --quiet", dir.path());
    EXPECT_EQ(r.exit_code, 2) << c.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad.h5")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad.h5.partial")));
  }
}

}  // namespace
}  // namespace uavmarl
