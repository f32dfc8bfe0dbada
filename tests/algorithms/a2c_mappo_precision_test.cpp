// A2C and MAPPO in mixed precision (nn.precision = bf16): their learners' products run in
// bf16, so the first iteration's losses differ from f32's in their bits yet stay within 1%
// (bf16_runs.h), and a checkpoint trained in one precision evaluates in the other and
// repeats its own final evaluation. Settings: each algorithm's tiny-world learning test's.
#include <gtest/gtest.h>

#include <string>

#include "tests/algorithms/bf16_runs.h"
#include "tests/algorithms/tiny_world.h"

namespace uavmarl {
namespace {

using test::kTinyWorld;
const std::string kTinyA2c =
    " --algo a2c --a2c.lr 1e-3 --a2c.hidden 64,64 --train.workers 4 --quiet --seed 5";
const std::string kTinyMappo =
    " --algo mappo --mappo.lr 1e-3 --mappo.hidden 64,64 --mappo.num_epochs 8 "
    "--mappo.train_batch_size 2000 --train.workers 4 --quiet --seed 5";

class Bf16Learner : public ::testing::TestWithParam<std::string> {};

TEST_P(Bf16Learner, FirstIterationDiffersFromF32WithinOnePercent) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_in_both_precisions(dir,
                                 kTinyWorld + GetParam() + " --train.env_steps 2000 --episodes 2");
  test::expect_first_iteration_close(dir, 0.01);
}

TEST_P(Bf16Learner, CheckpointOfOnePrecisionEvaluatesInTheOther) {
  SKIP_WITHOUT_BF16();
  test::ScratchDir dir;
  test::train_in_both_precisions(dir,
                                 kTinyWorld + GetParam() + " --train.env_steps 4000 --episodes 5");
  test::expect_checkpoints_evaluate_in_the_other_precision(dir, "5", "5");
}

INSTANTIATE_TEST_SUITE_P(A2cAndMappo, Bf16Learner, ::testing::Values(kTinyA2c, kTinyMappo),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.index == 0 ? std::string("A2c") : std::string("Mappo");
                         });

}  // namespace
}  // namespace uavmarl
