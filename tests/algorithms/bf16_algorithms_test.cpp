// Every built-in learner in mixed precision (nn.precision = bf16, core/nn/precision.h), each
// with its own tiny-world learning test's settings (seed 5):
//   - the first iteration's losses differ from the same run's in f32 in their bits, which
//     only bf16 products can cause, yet stay within 1% (bf16_runs.h; measured at most 3e-4,
//     IMPALA's and APPO's value loss);
//   - the curve has the same bits with 1 and 2 threads;
//   - a checkpoint trained in one precision evaluates in the other and repeats its own final
//     evaluation (the weights are fp32 masters either way);
//   - it learns the tiny world with its learning test's budget and margins, and the result
//     file says what ran (precision, the CPU's ISA, oneDNN's version).
// Where the CPU cannot run bf16 every case is skipped with the reason.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/nn/precision.h"
#include "tests/algorithms/bf16_runs.h"
#include "tests/algorithms/tiny_world.h"

namespace uavmarl {
namespace {

using test::kTinyWorld;

struct Learner {
  const char* name;
  std::string settings;      // the learning test's, with --quiet --seed 5
  std::string first_steps;   // --train.env_steps of one iteration (one update)
  std::string thread_extra;  // for the thread test: minibatch shards where the learner has them
  size_t curve_rows;         // iterations in the thread test's 8000 (async: 2000) steps
  std::string thread_steps;
  std::string learn_steps;  // the learning test's budget
  int learn_episodes;       // and its final evaluation's episodes
  double return_margin, success_margin;
};

// The learner's name where gtest would print its bytes (and ctest put them in the test's
// name, changing from build to build).
void PrintTo(const Learner& learner, std::ostream* out) { *out << learner.name; }

std::string tiny_ppo(const std::string& algo, const std::string& section) {
  return " --algo " + algo + " --" + section + ".lr 1e-3 --" + section + ".hidden 64,64 --" +
         section + ".num_epochs 8 --" + section +
         ".train_batch_size 2000 --train.workers 4 --quiet --seed 5";
}

std::string tiny_async(const std::string& algo) {
  return " --algo " + algo + " --" + algo + ".hidden 64,64 --" + algo + ".lr 1e-3 --" + algo +
         ".train_batch_size 100 --train.workers 4 --train.deterministic true --quiet --seed 5";
}

const Learner kLearners[] = {
    {"ppo", tiny_ppo("ppo", "ppo"), "2000", " --ppo.minibatch_shards 2", 4, "8000", "120000", 200,
     300.0, 0.5},
    {"ppo_large", tiny_ppo("ppo-large", "ppo_large"), "2000", " --ppo_large.minibatch_shards 2", 4,
     "8000", "120000", 200, 300.0, 0.5},
    {"ppo_lstm",
     " --algo ppo-lstm --ppo_lstm.lr 1e-3 --ppo_lstm.hidden 32 --ppo_lstm.cell_size 16 "
     "--ppo_lstm.num_epochs 8 --ppo_lstm.train_batch_size 2000 --train.workers 4 --quiet "
     "--seed 5",
     "2000", "", 4, "8000", "400000", 200, 400.0, 0.75},
    {"mappo", tiny_ppo("mappo", "mappo"), "2000", "", 4, "8000", "120000", 200, 300.0, 0.5},
    // 8 environments x 20 steps = 160 environment steps per gradient step.
    {"a2c", " --algo a2c --a2c.lr 1e-3 --a2c.hidden 64,64 --train.workers 4 --quiet --seed 5",
     "160", "", 50, "8000", "200000", 200, 300.0, 0.5},
    {"impala", tiny_async("impala"), "200", "", 20, "2000", "200000", 100, 300.0, 0.5},
    {"appo", tiny_async("appo"), "200", "", 20, "2000", "200000", 100, 300.0, 0.5},
};

class Bf16Training : public ::testing::TestWithParam<Learner> {};

TEST_P(Bf16Training, FirstIterationDiffersFromF32WithinOnePercent) {
  SKIP_WITHOUT_BF16();
  const Learner& l = GetParam();
  test::ScratchDir dir;
  test::train_in_both_precisions(
      dir, kTinyWorld + l.settings + " --train.env_steps " + l.first_steps + " --episodes 2");
  test::expect_first_iteration_close(dir, 0.01);
}

TEST_P(Bf16Training, SameSeedSameCurveWithOneOrTwoThreads) {
  SKIP_WITHOUT_BF16();
  const Learner& l = GetParam();
  test::ScratchDir dir;
  test::train_on_one_and_two_threads(dir, kTinyWorld + l.settings + l.thread_extra +
                                              " --nn.precision bf16 --train.env_steps " +
                                              l.thread_steps + " --episodes 5");
  test::expect_same_curve_bits(dir, l.curve_rows);
}

TEST_P(Bf16Training, CheckpointOfOnePrecisionEvaluatesInTheOther) {
  SKIP_WITHOUT_BF16();
  const Learner& l = GetParam();
  test::ScratchDir dir;
  test::train_in_both_precisions(
      dir, kTinyWorld + l.settings + " --train.env_steps " + l.thread_steps + " --episodes 5");
  test::expect_checkpoints_evaluate_in_the_other_precision(dir, 5);
}

TEST_P(Bf16Training, BeatsRandomClearlyOnTheTinyWorld) {
  SKIP_WITHOUT_BF16();
  const Learner& l = GetParam();
  test::ScratchDir dir;
  const test::VersusRandom v = test::train_versus_random(
      dir, l.settings + " --nn.precision bf16 --train.env_steps " + l.learn_steps,
      l.learn_episodes);
  EXPECT_GT(v.learned_return, v.random_return + l.return_margin)
      << v.learned_return << " vs " << v.random_return;
  EXPECT_GT(v.learned_success, v.random_success + l.success_margin)
      << v.learned_success << " vs " << v.random_success;
  auto file = h5::File::open_read_only(dir.file("learned.h5"));
  EXPECT_EQ(h5::read_string_attr(file, "nn_precision"), "bf16");
  // What ran: amx_bf16 or avx512_bf16, whichever this CPU gave the products.
  EXPECT_EQ(h5::read_string_attr(file, "cpu_isa"), nn::detected_cpu_features().isa());
  EXPECT_EQ(h5::read_string_attr(file, "onednn_version"), nn::onednn_version());
}

INSTANTIATE_TEST_SUITE_P(EveryLearner, Bf16Training, ::testing::ValuesIn(kLearners),
                         [](const ::testing::TestParamInfo<Learner>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace uavmarl
