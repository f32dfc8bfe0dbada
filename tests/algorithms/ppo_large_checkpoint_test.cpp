// ppo-large beyond what every learner must do (learning_test.cpp, where its settings and
// their value-target normalisation are explained): a checkpoint from before that
// normalisation still loads and plays as trained.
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
