// IMPALA and APPO learn the tiny world (10 x 10 cells, 2 UAVs, 1 depot, 2 clinics, 5
// deliveries to finish) in lock-step mode: after 200,000 environment steps the greedy
// policy must beat random play clearly. The paper reports both failing on its large task;
// here only a clear improvement over random is required. Smaller batches than RLlib's
// (100 steps, i.e. one fragment per update) and lr 1e-3 give the learner enough updates
// in a short budget.
#include <gtest/gtest.h>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::kTinyWorld;

double summary(const std::string& path, const std::string& attr) {
  auto file = h5::File::open_read_only(path);
  return h5::read_double_attr(h5::open_group(file, "eval/summary"), attr);
}

class AsyncLearning : public ::testing::TestWithParam<const char*> {};

TEST_P(AsyncLearning, BeatsRandomClearlyOnTheTinyWorld) {
  const std::string algo = GetParam();
  test::ScratchDir dir;
  const auto trained = test::run_uavmarl(
      "train " + kTinyWorld + " --algo " + algo + " --" + algo + ".hidden 64,64 --" + algo +
          ".lr 1e-3 --" + algo + ".train_batch_size 100 --train.workers 4 " +
          "--train.deterministic true --train.env_steps 200000 --episodes 100 --quiet --seed 5 " +
          "--out trained.h5",
      dir.path());
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  const auto random = test::run_uavmarl(
      "eval " + kTinyWorld + " --policy random --episodes 100 --seed 5 --quiet --out random.h5",
      dir.path());
  ASSERT_EQ(random.exit_code, 0) << random.output;

  const double learned_return = summary(dir.file("trained.h5"), "episode_return_mean");
  const double random_return = summary(dir.file("random.h5"), "episode_return_mean");
  const double learned_success = summary(dir.file("trained.h5"), "success_mean");
  const double random_success = summary(dir.file("random.h5"), "success_mean");
  // Random play earns about -290 and never succeeds; seed 5 reaches about +316 with every
  // episode a success. Margins: at least 300 more return and 50% more success.
  EXPECT_GT(learned_return, random_return + 300.0) << learned_return << " vs " << random_return;
  EXPECT_GT(learned_success, random_success + 0.5) << learned_success << " vs " << random_success;

  // eval --checkpoint rebuilds the policy from the file and repeats the final evaluation.
  test::expect_checkpoint_repeats_its_evaluation(dir, "trained.h5", 100);
}

INSTANTIATE_TEST_SUITE_P(ImpalaAndAppo, AsyncLearning, ::testing::Values("impala", "appo"));

}  // namespace
}  // namespace uavmarl
