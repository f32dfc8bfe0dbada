// ppo-large in mixed precision (nn.precision = bf16): its shared trunk and both heads run their
// products in bf16, so the first iteration's losses differ from f32's in their bits yet stay within
// 1% (bf16_runs.h; measured: at most 7e-5, the value loss's); the curve has the same bits with 1
// and 2 threads; a checkpoint trained in one precision evaluates in the other; and it learns the
// tiny world with ppo-large's learning-test settings and margins (ppo_large_learning_test.cpp).
#include <gtest/gtest.h>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "tests/algorithms/bf16_runs.h"
#include "tests/algorithms/tiny_world.h"

namespace uavmarl {
namespace {

using test::kTinyWorld;
// PpoLargeLearning's settings, seed 5.
const std::string kTinyPpoLarge =
    " --algo ppo-large --ppo_large.lr 1e-3 --ppo_large.hidden 64,64 --ppo_large.num_epochs 8 "
    "--ppo_large.train_batch_size 2000 --train.workers 4 --quiet --seed 5";

TEST(PpoLargeBf16, FirstIterationDiffersFromF32WithinOnePercent) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_in_both_precisions(
      dir, kTinyWorld + kTinyPpoLarge + " --train.env_steps 2000 --episodes 2");
  test::expect_first_iteration_close(dir, 0.01);
}

TEST(PpoLargeBf16, SameSeedSameCurveWithOneOrTwoThreads) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_on_one_and_two_threads(dir, kTinyWorld + kTinyPpoLarge +
                                              " --nn.precision bf16 --train.env_steps 8000 "
                                              "--ppo_large.minibatch_shards 2 --episodes 5");
  test::expect_same_curve_bits(dir, 4);
}

TEST(PpoLargeBf16, CheckpointOfOnePrecisionEvaluatesInTheOther) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_in_both_precisions(
      dir, kTinyWorld + kTinyPpoLarge + " --train.env_steps 4000 --episodes 5");
  test::expect_checkpoints_evaluate_in_the_other_precision(dir, "5", "5");
}

TEST(PpoLargeBf16, BeatsRandomClearlyOnTheTinyWorld) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  // PpoLargeLearning.BeatsRandomClearlyOnTheTinyWorld's run and margins.
  const test::VersusRandom v = test::train_versus_random(
      dir, kTinyPpoLarge + " --nn.precision bf16 --train.env_steps 120000");
  EXPECT_GT(v.learned_return, v.random_return + 300.0)
      << v.learned_return << " vs " << v.random_return;
  EXPECT_GT(v.learned_success, v.random_success + 0.5)
      << v.learned_success << " vs " << v.random_success;
  auto file = h5::File::open_read_only(dir.file("learned.h5"));
  EXPECT_EQ(h5::read_string_attr(file, "nn_precision"), "bf16");
}

}  // namespace
}  // namespace uavmarl
