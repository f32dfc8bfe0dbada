// results/compare_eval.py end to end on evaluations made by the real binary (the tiny
// world): the paired difference of a metric is the difference of the two means where every
// episode counts, a file compared with itself differs by exactly zero, and files of
// different episode seeds or environments, unknown metrics or missing files exit 2 naming
// the problem.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::CommandResult;
using test::ScratchDir;

CommandResult run_compare(const std::string& arguments, const std::string& directory) {
  return test::run_results_script("compare_eval.py", arguments, directory);
}

class CompareEval : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<ScratchDir>();
    for (const char* run :
         {"--policy greedy --seed 5 --out greedy.h5", "--policy random --seed 5 --out random.h5",
          "--policy random --seed 6 --out other.h5",
          "--policy random --seed 5 --fleet 3 --out three.h5",
          "--policy greedy --seed 5 --obs.depot_flag --out flag.h5"}) {
      const auto r = test::run_uavmarl(
          "eval " + test::kTinyWorld + " --episodes 40 --quiet " + std::string(run), dir_->path());
      ASSERT_EQ(r.exit_code, 0) << r.output;
    }
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::unique_ptr<ScratchDir> dir_;
};

std::unique_ptr<ScratchDir> CompareEval::dir_;

TEST_F(CompareEval, PairedDifferenceOfAlwaysDefinedMetricsIsTheDifferenceOfMeans) {
  const auto r = run_compare("greedy.h5 random.h5", dir_->path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double greedy = test::eval_summary(dir_->file("greedy.h5"), "episode_return_mean");
  const double random = test::eval_summary(dir_->file("random.h5"), "episode_return_mean");
  char expected[128];
  std::snprintf(expected, sizeof expected, "| episode_return | %.4f | %.4f | %+.4f |", greedy,
                random, greedy - random);
  EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
  for (const char* metric : {"| success |", "| deaths |", "| on_time_rate_urgent |"})
    EXPECT_NE(r.output.find(metric), std::string::npos) << metric;
}

TEST_F(CompareEval, AFileComparedWithItselfDiffersByZero) {
  const auto r = run_compare("greedy.h5 greedy.h5 --metrics delivered,deaths", dir_->path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("| +0.0000 | [+0.0000, +0.0000] | 40 |"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("| success |"), std::string::npos) << "only the metrics asked for";
}

TEST_F(CompareEval, RefusesWhatItCannotPair) {
  const auto seeds = run_compare("greedy.h5 other.h5", dir_->path());
  EXPECT_EQ(seeds.exit_code, 2) << seeds.output;
  EXPECT_NE(seeds.output.find("did not play the same episodes"), std::string::npos) << seeds.output;
  const auto world = run_compare("greedy.h5 three.h5", dir_->path());
  EXPECT_EQ(world.exit_code, 2) << world.output;
  EXPECT_NE(world.output.find("different worlds (fleet.size: 2 vs 3)"), std::string::npos)
      << world.output;
  // What a policy observes is not the world: two policies may differ in obs.* keys.
  const auto observed = run_compare("greedy.h5 flag.h5", dir_->path());
  EXPECT_EQ(observed.exit_code, 0) << observed.output;
  const auto metric = run_compare("greedy.h5 random.h5 --metrics nonsense", dir_->path());
  EXPECT_EQ(metric.exit_code, 2) << metric.output;
  EXPECT_NE(metric.output.find("no metric 'nonsense'"), std::string::npos) << metric.output;
  const auto missing = run_compare("greedy.h5 absent.h5", dir_->path());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("absent.h5: no such file"), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace uavmarl
