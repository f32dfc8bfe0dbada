// Every built-in learner learns the tiny world (tiny_world.h: random play earns about -290
// and never succeeds, greedy about +290 with 100%), each with its own settings, budget and
// margins (fixed seeds, no wall time):
//   - after its budget its greedy evaluation beats the random policy's over the same
//     episodes by its margins in return and success, its curve has one row per iteration,
//     its checkpoint holds its network's tensors (and the value normaliser's moments over
//     every agent step where it normalises), and `eval --checkpoint` repeats the final
//     evaluation from the file;
//   - a seeded run is a pure function of its configuration: the same learning curve bits
//     with 1 and 2 threads.
// Why each learner's settings are what they are:
//   ppo, ppo-large, mappo: lr 1e-3, a 64-64 network, 8 epochs, batches of 2000 steps, 4
//     workers. ppo-large on its defaults, which normalise the critic's targets: RLlib warns
//     that vf_loss_coeff must be tuned when the layers are shared, because with returns in
//     the hundreds the value error at weight 1.0 pulls the trunk's features away from the
//     policy (without normalisation, seeds 1-7 reached 0-100% success after 200,000 steps);
//     normalised targets keep the error near 1, so the weight stays 1.0 (seeds 5 and 6:
//     100%).
//   ppo-lstm: ppo's settings with a small recurrent net, trunk 32 then 16 LSTM cells, for
//     400,000 steps, on its defaults: the critic shares the trunk and the LSTM with the
//     actor, so its targets are normalised; without that the value gradient of raw returns
//     swamped the policy's unless the value loss was weighted down to 0.01. Seeds 1, 2, 3,
//     5 and 8 all reached 100% success and returns of 315-329; its margins, +400 and +0.75,
//     leave room for all of them.
//   a2c: A2C's defaults (fragments of 20 steps, entropy 0.01, vf 0.5, clip 40, summed loss)
//     but for lr 1e-3 and a 64-64 network, and 4 workers (8 environments: 160 environment
//     steps per gradient step). At the default lr 1e-4 A2C needs far more steps than a test
//     can afford.
//   impala, appo: lock-step mode, batches smaller than RLlib's (100 steps, one fragment per
//     update) and lr 1e-3, so the learner gets enough updates in a short budget. The paper
//     reports both failing on its large task; here only a clear gain over random is asked.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "tests/algorithms/tiny_world.h"

namespace uavmarl {
namespace {

struct Learner {
  const char* name;      // the test's
  std::string algo;      // --algo, and the file's `algorithm` attribute
  std::string settings;  // its train arguments beyond --algo (seed and output: the helpers')
  long learn_steps;      // the learning test's budget, in environment steps
  size_t learn_rows;     // its curve's iterations
  int learn_episodes;    // its final evaluation's episodes
  double return_margin, success_margin;
  std::vector<std::string> tensors;         // under train/checkpoint/parameters
  std::vector<std::string> absent_tensors;  // there, that its network must not have
  bool normalises_values;  // the checkpoint holds value_norm_count (2 UAVs per env step)
  long thread_steps;       // the thread test's budget
  size_t thread_rows;      // and its iterations
  std::vector<std::string> thread_fields;  // curve fields compared beyond the losses
};

// The learner's name where gtest would print its bytes (and ctest put them in the test's
// name, changing from build to build).
void PrintTo(const Learner& learner, std::ostream* out) { *out << learner.name; }

std::string tiny_ppo(const std::string& section) {
  return " --" + section + ".lr 1e-3 --" + section + ".hidden 64,64 --" + section +
         ".num_epochs 8 --" + section + ".train_batch_size 2000 --train.workers 4";
}

std::string tiny_async(const std::string& section) {
  return " --" + section + ".hidden 64,64 --" + section + ".lr 1e-3 --" + section +
         ".train_batch_size 100 --train.workers 4 --train.deterministic true";
}

const Learner kLearners[] = {
    {.name = "ppo",
     .algo = "ppo",
     .settings = tiny_ppo("ppo"),
     .learn_steps = 120000,
     .learn_rows = 60,  // 2000 environment steps per iteration
     .learn_episodes = 200,
     .return_margin = 300.0,
     .success_margin = 0.5,
     .tensors = {"actor/0/weight", "critic/0/weight"},
     .absent_tensors = {},
     .normalises_values = false,
     .thread_steps = 8000,
     .thread_rows = 4,
     .thread_fields = {}},
    {.name = "ppo_large",
     .algo = "ppo-large",
     .settings = tiny_ppo("ppo_large"),
     .learn_steps = 120000,
     .learn_rows = 60,
     .learn_episodes = 200,
     .return_margin = 300.0,
     .success_margin = 0.5,
     // One trunk and two heads, sized by ppo_large.hidden; no separate actor or critic.
     .tensors = {"trunk/0/weight", "trunk/1/weight", "logits/weight", "value/weight"},
     .absent_tensors = {"actor"},
     .normalises_values = true,
     .thread_steps = 8000,
     .thread_rows = 4,
     .thread_fields = {}},
    {.name = "ppo_lstm",
     .algo = "ppo-lstm",
     .settings = " --ppo_lstm.lr 1e-3 --ppo_lstm.hidden 32 --ppo_lstm.cell_size 16 "
                 "--ppo_lstm.num_epochs 8 --ppo_lstm.train_batch_size 2000 --train.workers 4",
     .learn_steps = 400000,
     .learn_rows = 200,
     .learn_episodes = 200,
     .return_margin = 400.0,
     .success_margin = 0.75,
     .tensors = {"lstm/weight_hh"},
     .absent_tensors = {},
     .normalises_values = true,
     .thread_steps = 8000,
     .thread_rows = 4,
     .thread_fields = {}},
    {.name = "mappo",
     .algo = "mappo",
     .settings = tiny_ppo("mappo"),
     .learn_steps = 120000,
     .learn_rows = 60,
     .learn_episodes = 200,
     .return_margin = 300.0,
     .success_margin = 0.5,
     .tensors = {"actor/0/weight", "critic/0/weight"},
     .absent_tensors = {},
     .normalises_values = true,
     .thread_steps = 8000,
     .thread_rows = 4,
     .thread_fields = {}},
    {.name = "a2c",
     .algo = "a2c",
     .settings = " --a2c.lr 1e-3 --a2c.hidden 64,64 --train.workers 4",
     .learn_steps = 200000,
     .learn_rows = 1250,  // one per gradient step: 8 environments x 20 steps
     .learn_episodes = 200,
     .return_margin = 300.0,
     .success_margin = 0.5,
     .tensors = {"actor/0/weight", "critic/0/weight"},
     .absent_tensors = {},
     .normalises_values = false,
     .thread_steps = 8000,
     .thread_rows = 50,
     .thread_fields = {"grad_norm"}},
    {.name = "impala",
     .algo = "impala",
     .settings = tiny_async("impala"),
     .learn_steps = 200000,
     .learn_rows = 2000,  // one per update of 100 environment steps
     .learn_episodes = 100,
     // Seed 5 reaches about +316 with every episode a success.
     .return_margin = 300.0,
     .success_margin = 0.5,
     .tensors = {"actor/0/weight", "critic/0/weight"},
     .absent_tensors = {},
     .normalises_values = false,
     .thread_steps = 2000,
     .thread_rows = 20,
     .thread_fields = {}},
    {.name = "appo",
     .algo = "appo",
     .settings = tiny_async("appo"),
     .learn_steps = 200000,
     .learn_rows = 2000,
     .learn_episodes = 100,
     .return_margin = 300.0,
     .success_margin = 0.5,
     .tensors = {"actor/0/weight", "critic/0/weight"},
     .absent_tensors = {},
     .normalises_values = false,
     .thread_steps = 2000,
     .thread_rows = 20,
     .thread_fields = {}},
};

class Learning : public ::testing::TestWithParam<Learner> {};

TEST_P(Learning, BeatsRandomClearlyOnTheTinyWorld) {
  const Learner& l = GetParam();
  test::ScratchDir dir;
  const test::VersusRandom v = test::train_versus_random(
      dir, "--algo " + l.algo + l.settings + " --train.env_steps " + std::to_string(l.learn_steps),
      l.learn_episodes);
  EXPECT_GT(v.learned_return, v.random_return + l.return_margin)
      << v.learned_return << " vs " << v.random_return;
  EXPECT_GT(v.learned_success, v.random_success + l.success_margin)
      << v.learned_success << " vs " << v.random_success;
  if (std::isnan(v.learned_return)) return;  // a command failed: no files to read

  auto file = h5::File::open_read_only(dir.file("learned.h5"));
  EXPECT_EQ(h5::read_string_attr(file, "algorithm"), l.algo);
  EXPECT_EQ(h5::table_rows(file, "train/curve"), l.learn_rows);
  for (const std::string& tensor : l.tensors)
    EXPECT_TRUE(h5::exists(file, "train/checkpoint/parameters/" + tensor)) << tensor;
  for (const std::string& tensor : l.absent_tensors)
    EXPECT_FALSE(h5::exists(file, "train/checkpoint/parameters/" + tensor)) << tensor;
  const auto checkpoint = h5::open_group(file, "train/checkpoint");
  if (l.normalises_values) {
    EXPECT_EQ(h5::read_double_attr(checkpoint, "value_norm_count"), l.learn_steps * 2.0);
  } else {
    EXPECT_FALSE(h5::has_attr(checkpoint, "value_norm_count"));
  }

  test::expect_checkpoint_repeats_its_evaluation(dir, "learned.h5", l.learn_episodes);
}

TEST_P(Learning, SameSeedSameCurveWithOneOrTwoThreads) {
  const Learner& l = GetParam();
  test::ScratchDir dir;
  test::train_on_one_and_two_threads(dir, test::kTinyWorld + " --algo " + l.algo + l.settings +
                                              " --quiet --seed 5 --train.env_steps " +
                                              std::to_string(l.thread_steps) + " --episodes 5");
  test::expect_same_curve_bits(dir, l.thread_rows, l.thread_fields);
}

INSTANTIATE_TEST_SUITE_P(EveryLearner, Learning, ::testing::ValuesIn(kLearners),
                         [](const ::testing::TestParamInfo<Learner>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace uavmarl
