// IMPALA and APPO in mixed precision (nn.precision = bf16): the learner's actor-critic, its
// bootstrap copy, the actors' policies (fp32 at their 4-column batches here) and APPO's target
// network take the run's precision, so the first update's losses differ from f32's in their bits
// yet stay within 1% (bf16_runs.h; measured: at most 3e-4, the value loss's, in both); lock-step
// runs have the same curve bits with 1 and 2 threads; a checkpoint trained in one precision
// evaluates in the other; and both learn the tiny world with AsyncLearning's settings and margins
// (impala_learning_test.cpp).
#include <gtest/gtest.h>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "tests/algorithms/bf16_runs.h"
#include "tests/algorithms/tiny_world.h"

namespace uavmarl {
namespace {

using test::kTinyWorld;

// AsyncLearning's settings for ALGO, seed 5, lock-step.
std::string tiny_async(const std::string& algo) {
  return " --algo " + algo + " --" + algo + ".hidden 64,64 --" + algo + ".lr 1e-3 --" + algo +
         ".train_batch_size 100 --train.workers 4 --train.deterministic true --quiet --seed 5";
}

class AsyncBf16 : public ::testing::TestWithParam<const char*> {};

TEST_P(AsyncBf16, FirstUpdateDiffersFromF32WithinOnePercent) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_in_both_precisions(
      dir, kTinyWorld + tiny_async(GetParam()) + " --train.env_steps 200 --episodes 2");
  test::expect_first_iteration_close(dir, 0.01);
}

TEST_P(AsyncBf16, SameSeedSameCurveWithOneOrTwoThreads) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_on_one_and_two_threads(dir, kTinyWorld + tiny_async(GetParam()) +
                                              " --nn.precision bf16 --train.env_steps 2000 "
                                              "--episodes 5");
  test::expect_same_curve_bits(dir, 20);  // 2000 / 100 per update
}

TEST_P(AsyncBf16, CheckpointOfOnePrecisionEvaluatesInTheOther) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_in_both_precisions(
      dir, kTinyWorld + tiny_async(GetParam()) + " --train.env_steps 2000 --episodes 5");
  test::expect_checkpoints_evaluate_in_the_other_precision(dir, "5", "5");
}

TEST_P(AsyncBf16, BeatsRandomClearlyOnTheTinyWorld) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  // AsyncLearning.BeatsRandomClearlyOnTheTinyWorld's run (100 final episodes) and margins.
  const auto trained = test::run_uavmarl("train " + kTinyWorld + tiny_async(GetParam()) +
                                             " --nn.precision bf16 --train.env_steps 200000 "
                                             "--episodes 100 --out trained.h5",
                                         dir.path());
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  const auto random = test::run_uavmarl(
      "eval " + kTinyWorld + " --policy random --episodes 100 --seed 5 --quiet --out random.h5",
      dir.path());
  ASSERT_EQ(random.exit_code, 0) << random.output;
  const double learned_return = test::eval_summary(dir.file("trained.h5"), "episode_return_mean");
  const double random_return = test::eval_summary(dir.file("random.h5"), "episode_return_mean");
  const double learned_success = test::eval_summary(dir.file("trained.h5"), "success_mean");
  const double random_success = test::eval_summary(dir.file("random.h5"), "success_mean");
  EXPECT_GT(learned_return, random_return + 300.0) << learned_return << " vs " << random_return;
  EXPECT_GT(learned_success, random_success + 0.5) << learned_success << " vs " << random_success;
  auto file = h5::File::open_read_only(dir.file("trained.h5"));
  EXPECT_EQ(h5::read_string_attr(file, "nn_precision"), "bf16");
}

INSTANTIATE_TEST_SUITE_P(ImpalaAndAppo, AsyncBf16, ::testing::Values("impala", "appo"));

}  // namespace
}  // namespace uavmarl
