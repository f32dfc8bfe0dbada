// A2C learns the tiny world: after 200,000 environment steps (1,250 gradient steps) its
// greedy-action evaluation must beat the random policy by a wide margin in both return
// and success; `eval --checkpoint` rebuilds it from the file; and a seeded run is a pure
// function of its configuration: the same learning curve bits with 1 and 2 threads.
//
// Settings: A2C's defaults (fragments of 20 steps, entropy 0.01, vf 0.5, clip 40, summed
// loss) but for lr 1e-3 and a 64-64 network, the small-network settings of the PPO test,
// and 4 workers (8 environments: 160 environment steps per gradient step). At the
// default lr 1e-4 A2C needs far more steps than a test can afford.
#include <gtest/gtest.h>

#include <cstring>

#include "core/io/table_io.h"
#include "tests/algorithms/tiny_world.h"

namespace uavmarl {
namespace {

const std::string kTinyA2c = "--algo a2c --a2c.lr 1e-3 --a2c.hidden 64,64 --train.workers 4";

TEST(A2cLearning, BeatsRandomClearlyOnTheTinyWorld) {
  test::ScratchDir dir;
  const auto v = test::train_versus_random(dir, kTinyA2c + " --train.env_steps 200000");
  // Margins as PPO's: at least 300 more return and 50 points more success than random.
  EXPECT_GT(v.learned_return, v.random_return + 300.0)
      << v.learned_return << " vs " << v.random_return;
  EXPECT_GT(v.learned_success, v.random_success + 0.5)
      << v.learned_success << " vs " << v.random_success;

  auto file = h5::File::open_read_only(dir.file("learned.h5"));
  EXPECT_EQ(h5::read_string_attr(file, "algorithm"), "a2c");
  // One row per gradient step: 200000 / (8 environments x 20 steps).
  EXPECT_EQ(h5::table_rows(file, "train/curve"), 1250u);
  EXPECT_TRUE(h5::exists(file, "train/checkpoint/parameters/actor/0/weight"));
  EXPECT_TRUE(h5::exists(file, "train/checkpoint/parameters/critic/0/weight"));

  test::expect_checkpoint_repeats_its_evaluation(dir, "learned.h5", 200);
}

TEST(A2cLearning, SameSeedSameCurveWithOneOrTwoThreads) {
  test::ScratchDir dir;
  for (const char* threads : {"1", "2"}) {
    const auto r = test::run_uavmarl("train " + test::kTinyWorld + " " + kTinyA2c +
                                         " --train.env_steps 8000 --episodes 5 --seed 5 --quiet "
                                         "--threads " +
                                         threads + " --out t" + threads + ".h5",
                                     dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  auto one = h5::File::open_read_only(dir.file("t1.h5"));
  auto two = h5::File::open_read_only(dir.file("t2.h5"));
  for (const char* field :
       {"episode_return_mean", "policy_loss", "value_loss", "kl", "entropy", "grad_norm"}) {
    const auto a = h5::read_column<double>(one, "train/curve", field);
    const auto b = h5::read_column<double>(two, "train/curve", field);
    ASSERT_EQ(a.size(), 50u);  // 8000 / 160
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(std::memcmp(&a[k], &b[k], sizeof(double)), 0) << field << " row " << k;
    }
  }
}

}  // namespace
}  // namespace uavmarl
