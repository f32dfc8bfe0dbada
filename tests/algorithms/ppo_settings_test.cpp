// The finding of algorithms/LEARNING.md, as a test on a small Brussels-like world
// (tests/algorithms/data/small_brussels.ini: the Brussels map, 4 UAVs, 5 deliveries): at
// the same budget and seed, PPO with uavmarl's defaults completes most missions, while the
// paper's stated set-up (RLlib's literal PPOConfig through --preset rllib-defaults, with
// the paper's lr 3e-4) completes few. Measured when written: 0.925 against 0.105.
#include <gtest/gtest.h>

#include "tests/algorithms/tiny_world.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

const std::string kSmallBrussels = std::string("train --config ") + UAVMARL_SOURCE_DIR +
                                   "/tests/algorithms/data/small_brussels.ini --seed 3 --quiet";

TEST(PpoSettings, DefaultsCompleteMissionsWhereRllibsLiteralSettingsDoNot) {
  test::ScratchDir dir;
  const auto chosen = test::run_uavmarl(kSmallBrussels + " --out chosen.h5", dir.path());
  ASSERT_EQ(chosen.exit_code, 0) << chosen.output;
  const auto literal = test::run_uavmarl(
      kSmallBrussels + " --preset rllib-defaults --ppo.lr 3e-4 --out literal.h5", dir.path());
  ASSERT_EQ(literal.exit_code, 0) << literal.output;
  const double chosen_success = test::eval_summary(dir.file("chosen.h5"), "success_mean");
  const double literal_success = test::eval_summary(dir.file("literal.h5"), "success_mean");
  EXPECT_GE(chosen_success, 0.75) << chosen_success;
  EXPECT_LE(literal_success, 0.35) << literal_success;
}

}  // namespace
}  // namespace uavmarl
