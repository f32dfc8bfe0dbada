// MAPPO learns the tiny world (10 x 10 cells, 2 UAVs, 1 depot, 2 clinics, 5 deliveries to
// finish) with PPO's tiny-world settings: after 120,000 environment steps its greedy
// evaluation must beat the random policy clearly in return and success (fixed seeds, no
// wall time). Its checkpoint is a policy on the actor alone: `uavmarl eval --checkpoint`
// repeats the final evaluation, and the normaliser's moments are in the file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::kTinyWorld;
const std::string kTinyMappo =
    " --algo mappo --mappo.lr 1e-3 --mappo.hidden 64,64 --mappo.num_epochs 8 "
    "--mappo.train_batch_size 2000 --train.workers 4 --quiet --seed 5";

TEST(MappoLearning, BeatsRandomClearlyOnTheTinyWorld) {
  test::ScratchDir dir;
  const test::VersusRandom v =
      test::train_versus_random(dir, kTinyMappo + " --train.env_steps 120000");
  // Random play earns about -290 and never succeeds; greedy about +290 with 100%.
  EXPECT_GT(v.learned_return, v.random_return + 300.0)
      << v.learned_return << " vs " << v.random_return;
  EXPECT_GT(v.learned_success, v.random_success + 0.5)
      << v.learned_success << " vs " << v.random_success;

  auto file = h5::File::open_read_only(dir.file("learned.h5"));
  EXPECT_EQ(h5::read_string_attr(file, "algorithm"), "mappo");
  EXPECT_EQ(h5::table_rows(file, "train/curve"), 60u);  // 120000 / 2000 per iteration
  const auto algorithm = h5::open_group(file, "train/checkpoint");
  EXPECT_EQ(h5::read_double_attr(algorithm, "value_norm_count"), 120000.0 * 2);  // agent steps

  test::expect_checkpoint_repeats_its_evaluation(dir, "learned.h5", 200);
}

TEST(MappoCommand, TrainWritesAFileAndEvalCheckpointPlaysIt) {
  test::ScratchDir dir;
  const auto trained = test::run_uavmarl(
      "train " + kTinyWorld + kTinyMappo + " --train.env_steps 4000 --episodes 5 --out m.h5",
      dir.path());
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  auto file = h5::File::open_read_only(dir.file("m.h5"));
  EXPECT_EQ(h5::table_rows(file, "train/curve"), 2u);
  EXPECT_TRUE(h5::exists(file, "train/checkpoint"));
  const auto eval = test::run_uavmarl(
      "eval --checkpoint m.h5 " + kTinyWorld + " --episodes 5 --seed 5 --quiet --out e.h5",
      dir.path());
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  EXPECT_TRUE(std::isfinite(test::eval_summary(dir.file("e.h5"), "episode_return_mean")));
  const auto plain = test::run_uavmarl("train " + kTinyWorld + kTinyMappo +
                                           " --mappo.vf_normalize false --train.env_steps 2000 "
                                           "--episodes 2 --out plain.h5",
                                       dir.path());
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
}

}  // namespace
}  // namespace uavmarl
