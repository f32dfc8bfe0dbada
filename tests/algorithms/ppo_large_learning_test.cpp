// ppo-large (one trunk shared by actor and critic) learns the tiny world: after 120,000
// environment steps its greedy-action evaluation must beat the random policy by a wide
// margin in both return and success, and `eval --checkpoint` rebuilds its network from
// the file.
//
// Settings: PPO's learning-test settings (ppo_learning_test.cpp: lr 1e-3, a 64-64
// network, 8 epochs, batches of 2000 steps, 4 workers) under ppo_large.*, on ppo-large's
// defaults, which normalise the critic's targets (ppo_large.vf_normalize): RLlib warns
// that vf_loss_coeff must be tuned when the layers are shared, because with returns in
// the hundreds the value error at weight 1.0 pulls the trunk's features away from the
// policy (without normalisation, seeds 1-7 reached 0-100% success after 200,000 steps).
// Normalised targets keep the error near 1, so the weight stays 1.0 (seeds 5 and 6: 100%).
#include <gtest/gtest.h>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "tests/algorithms/tiny_world.h"

namespace uavmarl {
namespace {

const std::string kTinyPpoLarge =
    "--algo ppo-large --ppo_large.lr 1e-3 --ppo_large.hidden 64,64 --ppo_large.num_epochs 8 "
    "--ppo_large.train_batch_size 2000 --train.workers 4";

TEST(PpoLargeLearning, BeatsRandomClearlyOnTheTinyWorld) {
  test::ScratchDir dir;
  const auto v = test::train_versus_random(dir, kTinyPpoLarge + " --train.env_steps 120000");
  // Margins as PPO's: at least 300 more return and 50 points more success than random.
  EXPECT_GT(v.learned_return, v.random_return + 300.0)
      << v.learned_return << " vs " << v.random_return;
  EXPECT_GT(v.learned_success, v.random_success + 0.5)
      << v.learned_success << " vs " << v.random_success;

  auto file = h5::File::open_read_only(dir.file("learned.h5"));
  EXPECT_EQ(h5::read_string_attr(file, "algorithm"), "ppo-large");
  EXPECT_EQ(h5::table_rows(file, "train/curve"), 60u);  // 120000 / 2000 per iteration
  // One trunk and two heads, sized by ppo_large.hidden; no separate actor or critic.
  for (const char* tensor : {"trunk/0/weight", "trunk/1/weight", "logits/weight", "value/weight"})
    EXPECT_TRUE(h5::exists(file, std::string("train/checkpoint/parameters/") + tensor)) << tensor;
  EXPECT_FALSE(h5::exists(file, "train/checkpoint/parameters/actor"));

  test::expect_checkpoint_repeats_its_evaluation(dir, "learned.h5", 200);
}

// A checkpoint written before ppo_large.vf_normalize existed stores a configuration without
// the key, which now defaults to true, and no normaliser moments: it was trained without
// normalisation and must still load and play as trained.
TEST(PpoLargeCheckpoint, FromBeforeValueNormalisationStillLoads) {
  test::ScratchDir dir;
  const auto trained = test::run_uavmarl(
      "train " + test::kTinyWorld + " " + kTinyPpoLarge +
          " --ppo_large.vf_normalize false --train.env_steps 4000 --episodes 10 --seed 5 --quiet "
          "--out old.h5",
      dir.path());
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  ASSERT_TRUE(
      test::erase_stored_config_line(dir.file("old.h5"), "ppo_large", "vf_normalize = false\n"));
  {
    auto file = h5::File::open_read_only(dir.file("old.h5"));
    ASSERT_FALSE(h5::has_attr(h5::open_group(file, "train/checkpoint"), "value_norm_count"));
  }
  test::expect_checkpoint_repeats_its_evaluation(dir, "old.h5", 10);
}

}  // namespace
}  // namespace uavmarl
