// mappo's commands on the tiny world (its learning: learning_test.cpp): `train` writes a
// file whose checkpoint is a policy on the actor alone, which `eval --checkpoint` plays,
// and a run without value-target normalisation works too.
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
