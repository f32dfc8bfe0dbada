// PPO in mixed precision (nn.precision = bf16, core/nn/precision.h) on the tiny world: it
// learns as fp32 does, its curve has the same bits with 1 and 2 threads, a checkpoint
// trained in one precision evaluates in the other and repeats its evaluation, its first
// iteration differs from f32's within 1% (bf16_runs.h), and result files say what ran. Where
// the CPU lacks AMX, bf16 is refused with exit code 2 and auto falls back to f32.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/table_io.h"
#include "core/nn/precision.h"
#include "tests/algorithms/bf16_runs.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::kTinyWorld;
const std::string kTinyPpo =
    " --algo ppo --ppo.lr 1e-3 --ppo.hidden 64,64 --ppo.num_epochs 8 --ppo.train_batch_size 2000 "
    "--train.workers 4 --quiet --seed 5";

TEST(PpoBf16, BeatsRandomClearlyOnTheTinyWorld) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  // The margins of PpoLearning.BeatsRandomClearlyOnTheTinyWorld.
  const test::VersusRandom v =
      test::train_versus_random(dir, kTinyPpo + " --nn.precision bf16 --train.env_steps 120000");
  EXPECT_GT(v.learned_return, v.random_return + 300.0)
      << v.learned_return << " vs " << v.random_return;
  EXPECT_GT(v.learned_success, v.random_success + 0.5)
      << v.learned_success << " vs " << v.random_success;
  auto file = h5::File::open_read_only(dir.file("learned.h5"));
  EXPECT_EQ(h5::read_string_attr(file, "nn_precision"), "bf16");
  EXPECT_EQ(h5::read_string_attr(file, "cpu_isa"), "amx_bf16");
  EXPECT_EQ(h5::read_string_attr(file, "onednn_version"), nn::onednn_version());
}

TEST(PpoBf16, SameSeedSameCurveWithOneOrTwoThreads) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_on_one_and_two_threads(dir, kTinyWorld + kTinyPpo +
                                              " --nn.precision bf16 --train.env_steps 8000 "
                                              "--ppo.minibatch_shards 2 --episodes 5");
  test::expect_same_curve_bits(dir, 4);
}

TEST(PpoBf16, FirstIterationDiffersFromF32WithinOnePercent) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_in_both_precisions(dir,
                                 kTinyWorld + kTinyPpo + " --train.env_steps 2000 --episodes 2");
  test::expect_first_iteration_close(dir, 0.01);
}

// The weights are fp32 in both precisions, so a checkpoint is the same either way.
TEST(PpoBf16, CheckpointOfOnePrecisionEvaluatesInTheOther) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_in_both_precisions(dir,
                                 kTinyWorld + kTinyPpo + " --train.env_steps 4000 --episodes 5");
  test::expect_checkpoints_evaluate_in_the_other_precision(dir, "5", "5");
}

// Runs everywhere: on a CPU without AMX bf16 is refused and auto is f32; with AMX, auto is
// bf16. The refusal itself is tested with injected CPU features in precision_test.cpp.
TEST(PpoPrecision, AutoResolvesByTheCpuAndBf16NeedsAmx) {
  test::ScratchDir dir;
  const auto bf16 =
      test::run_uavmarl("train " + kTinyWorld + kTinyPpo +
                            " --nn.precision bf16 --train.env_steps 2000 --episodes 2 --out b.h5",
                        dir.path());
  const auto automatic =
      test::run_uavmarl("train " + kTinyWorld + kTinyPpo +
                            " --nn.precision auto --train.env_steps 2000 --episodes 2 --out a.h5",
                        dir.path());
  ASSERT_EQ(automatic.exit_code, 0) << automatic.output;
  auto file = h5::File::open_read_only(dir.file("a.h5"));
  EXPECT_EQ(h5::read_string_attr(file, "nn_precision"), test::cpu_runs_bf16() ? "bf16" : "f32");
  if (test::cpu_runs_bf16()) {
    EXPECT_EQ(bf16.exit_code, 0) << bf16.output;
  } else {
    EXPECT_EQ(bf16.exit_code, 2) << bf16.output;
    EXPECT_NE(bf16.output.find("amx_bf16"), std::string::npos) << bf16.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("b.h5")));
  }
}

}  // namespace
}  // namespace uavmarl
