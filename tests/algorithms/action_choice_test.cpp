// ActionChoice (algorithms/common/action_choice.h): argmax takes each UAV's most likely
// action; sampling follows the logits and repeats exactly for the same episode seed.
#include "algorithms/common/action_choice.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace uavmarl {
namespace {

nn::Matrix<float> logits_for(const std::vector<std::array<float, 5>>& columns) {
  nn::Matrix<float> logits(5, static_cast<nn::Index>(columns.size()));
  for (size_t c = 0; c < columns.size(); ++c) {
    for (int r = 0; r < 5; ++r) logits(r, static_cast<nn::Index>(c)) = columns[c][r];
  }
  return logits;
}

TEST(ActionChoice, ArgmaxTakesEachUavsMostLikelyAction) {
  const auto logits = logits_for({{0, 3, 1, 0, 0}, {0, 0, 0, 0, 2}, {5, 1, 1, 1, 1}});
  ActionChoice choice(false);
  choice.begin_episode(7, 3);
  std::vector<int8_t> actions(3, -1);
  choice.choose(logits, actions);
  EXPECT_EQ(actions, (std::vector<int8_t>{1, 4, 0}));
}

TEST(ActionChoice, SamplesFollowTheLogitsAndRepeatForTheSameSeed) {
  const float log_third = std::log(1.0f / 3.0f), log_two_thirds = std::log(2.0f / 3.0f);
  const auto logits = logits_for({{-1e9f, log_third, log_two_thirds, -1e9f, -1e9f}});
  ActionChoice first(true), second(true);
  first.begin_episode(11, 1);
  second.begin_episode(11, 1);
  std::vector<int8_t> a(1), b(1);
  int souths = 0;
  constexpr int kDraws = 6000;
  for (int i = 0; i < kDraws; ++i) {
    first.choose(logits, a);
    second.choose(logits, b);
    ASSERT_EQ(a, b) << "draw " << i;
    ASSERT_TRUE(a[0] == 1 || a[0] == 2) << "an action of probability 0 was drawn";
    souths += a[0] == 2;
  }
  EXPECT_NEAR(static_cast<double>(souths) / kDraws, 2.0 / 3.0, 0.03);
}

TEST(ActionChoice, AnotherEpisodeSeedGivesAnotherSequence) {
  const auto logits = logits_for({{0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}});
  ActionChoice first(true), second(true);
  first.begin_episode(1, 2);
  second.begin_episode(2, 2);
  std::vector<int8_t> a(2), b(2);
  int differing = 0;
  for (int i = 0; i < 50; ++i) {
    first.choose(logits, a);
    second.choose(logits, b);
    differing += a != b;
  }
  EXPECT_GT(differing, 10);
}

}  // namespace
}  // namespace uavmarl
