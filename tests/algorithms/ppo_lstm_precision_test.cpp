// ppo-lstm in mixed precision (nn.precision = bf16): its dense trunk, its heads and the LSTM's
// chunk-wide products run in bf16 (its recurrent products too above 16 sequences:
// core/nn/lstm.h), so the first iteration's losses differ from f32's in their bits yet stay
// within 1% (bf16_runs.h; measured: at most 8e-5, the value loss's); the curve has the same
// bits with 1 and 2 threads; a checkpoint trained in one precision evaluates in the other; and
// it learns the tiny world with ppo-lstm's learning-test settings and margins
// (ppo_lstm_learning_test.cpp).
#include <gtest/gtest.h>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "tests/algorithms/bf16_runs.h"
#include "tests/algorithms/tiny_world.h"

namespace uavmarl {
namespace {

using test::kTinyWorld;
// PpoLstmLearning's settings, seed 5.
const std::string kTinyLstm =
    " --algo ppo-lstm --ppo_lstm.lr 1e-3 --ppo_lstm.hidden 32 --ppo_lstm.cell_size 16 "
    "--ppo_lstm.num_epochs 8 --ppo_lstm.train_batch_size 2000 --train.workers 4 --quiet --seed 5";

TEST(PpoLstmBf16, FirstIterationDiffersFromF32WithinOnePercent) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_in_both_precisions(dir,
                                 kTinyWorld + kTinyLstm + " --train.env_steps 2000 --episodes 2");
  test::expect_first_iteration_close(dir, 0.01);
}

TEST(PpoLstmBf16, SameSeedSameCurveWithOneOrTwoThreads) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_on_one_and_two_threads(
      dir, kTinyWorld + kTinyLstm + " --nn.precision bf16 --train.env_steps 8000 --episodes 5");
  test::expect_same_curve_bits(dir, 4);
}

TEST(PpoLstmBf16, CheckpointOfOnePrecisionEvaluatesInTheOther) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_in_both_precisions(dir,
                                 kTinyWorld + kTinyLstm + " --train.env_steps 4000 --episodes 5");
  test::expect_checkpoints_evaluate_in_the_other_precision(dir, "5", "5");
}

TEST(PpoLstmBf16, BeatsRandomClearlyOnTheTinyWorld) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  // PpoLstmLearning.BeatsRandomClearlyOnTheTinyWorld's run (400,000 steps) and margins.
  const test::VersusRandom v =
      test::train_versus_random(dir, kTinyLstm + " --nn.precision bf16 --train.env_steps 400000");
  EXPECT_GT(v.learned_return, v.random_return + 400.0)
      << v.learned_return << " vs " << v.random_return;
  EXPECT_GT(v.learned_success, v.random_success + 0.75)
      << v.learned_success << " vs " << v.random_success;
  auto file = h5::File::open_read_only(dir.file("learned.h5"));
  EXPECT_EQ(h5::read_string_attr(file, "nn_precision"), "bf16");
}

}  // namespace
}  // namespace uavmarl
