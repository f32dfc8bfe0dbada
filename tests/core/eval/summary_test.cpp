// The 95% intervals of /eval/summary stay inside each metric's range (core/eval/summary.h):
// Wilson's score interval for success, against published values, including no success,
// every success and a single episode; Student's t clipped to [0, 1] for per-episode rates
// and at 0 for counts and times; plain t for returns.
#include "core/eval/summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace uavmarl {
namespace {

std::vector<double> successes(int k, int n) {
  std::vector<double> values(n, 0.0);
  for (int i = 0; i < k; ++i) values[i] = 1.0;
  return values;
}

// Wilson's interval of k successes in n trials at 95%, as tabulated (e.g. Newcombe 1998,
// Statistics in Medicine 17: 857-872, method 3): 0/10 -> [0, 0.2775], 5/10 -> [0.2366,
// 0.7634], 10/10 -> [0.7225, 1].
TEST(Summary, SuccessTakesWilsonsInterval) {
  struct Case {
    int k, n;
    double low, high;
  };
  for (const Case c :
       {Case{0, 10, 0.0, 0.2775}, Case{5, 10, 0.2366, 0.7634}, Case{10, 10, 0.7225, 1.0},
        Case{1, 1, 0.2065, 1.0}, Case{0, 1, 0.0, 0.7935}, Case{199, 200, 0.9722, 0.9991}}) {
    const MetricSummary s = summarise("success", successes(c.k, c.n), MetricRange::kZeroOrOne);
    EXPECT_NEAR(s.mean, static_cast<double>(c.k) / c.n, 1e-12);
    EXPECT_NEAR(s.ci95_low, c.low, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(s.ci95_high, c.high, 5e-5) << c.k << "/" << c.n;
    EXPECT_GE(s.ci95_low, 0.0);
    EXPECT_LE(s.ci95_high, 1.0);
  }
}

TEST(Summary, NoSuccessOrEverySuccessStillHasAWidth) {
  const MetricSummary none = summarise("success", successes(0, 200), MetricRange::kZeroOrOne);
  EXPECT_EQ(none.ci95_low, 0.0);
  EXPECT_GT(none.ci95_high, 0.01);  // 200 failures do not prove a rate of exactly 0
  const MetricSummary all = summarise("success", successes(200, 200), MetricRange::kZeroOrOne);
  EXPECT_LT(all.ci95_low, 0.99);
  EXPECT_EQ(all.ci95_high, 1.0);
}

// Two episodes of on-time rates 0.2 and 0.9: t's 0.55 +- 12.706 * 0.495 / 1.414 reaches
// below 0 and above 1, and is clipped to [0, 1]; with many episodes t keeps its own width.
TEST(Summary, PerEpisodeRatesAreClippedToZeroToOne) {
  const MetricSummary two = summarise("on_time_rate", {0.2, 0.9}, MetricRange::kUnitInterval);
  EXPECT_NEAR(two.mean, 0.55, 1e-12);
  EXPECT_EQ(two.ci95_low, 0.0);
  EXPECT_EQ(two.ci95_high, 1.0);
  std::vector<double> many;
  for (int i = 0; i < 100; ++i) many.push_back(i % 2 == 0 ? 0.3 : 0.5);
  const MetricSummary s = summarise("on_time_rate", many, MetricRange::kUnitInterval);
  const MetricSummary t = summarise("on_time_rate", many, MetricRange::kAny);
  EXPECT_EQ(s.ci95_low, t.ci95_low);
  EXPECT_EQ(s.ci95_high, t.ci95_high);
  EXPECT_GT(s.ci95_low, 0.38);
  EXPECT_LT(s.ci95_high, 0.42);
}

// Deaths of 0 and 6 in two episodes: t's interval is 3 +- 12.706 * 4.243 / 1.414 =
// [-35.1, 41.1]; no count is negative, so it reads [0, 41.1].
TEST(Summary, CountsAndTimesAreClippedAtZero) {
  const MetricSummary s = summarise("deaths", {0.0, 6.0}, MetricRange::kNonNegative);
  EXPECT_EQ(s.ci95_low, 0.0);
  EXPECT_NEAR(s.ci95_high, 3.0 + 12.706 * std::sqrt(18.0) / std::sqrt(2.0), 1e-9);
  const MetricSummary wide = summarise("deaths", {0.0, 6.0}, MetricRange::kAny);
  EXPECT_LT(wide.ci95_low, 0.0);  // what the clip removes
  EXPECT_EQ(wide.ci95_high, s.ci95_high);
}

TEST(Summary, ReturnsKeepStudentsT) {
  const MetricSummary s = summarise("episode_return", {-10.0, -20.0, -30.0}, MetricRange::kAny);
  EXPECT_NEAR(s.mean, -20.0, 1e-12);
  EXPECT_NEAR(s.ci95_low, -20.0 - 4.303 * 10.0 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(s.ci95_high, -20.0 + 4.303 * 10.0 / std::sqrt(3.0), 1e-9);
}

TEST(Summary, OneEpisodeHasNoSpreadForT) {
  const MetricSummary count = summarise("deaths", {3.0}, MetricRange::kNonNegative);
  EXPECT_EQ(count.mean, 3.0);
  EXPECT_TRUE(std::isnan(count.ci95_low) && std::isnan(count.ci95_high));
  const MetricSummary rate = summarise("success", {1.0}, MetricRange::kZeroOrOne);
  EXPECT_NEAR(rate.ci95_low, 0.2065, 5e-5);  // Wilson is defined for one trial
  EXPECT_EQ(rate.ci95_high, 1.0);
  const MetricSummary undefined = summarise("on_time_rate", {NAN, NAN}, MetricRange::kUnitInterval);
  EXPECT_EQ(undefined.count, 0);
  EXPECT_TRUE(std::isnan(undefined.mean));
}

// Every column's interval follows its range: success a flag, the on-time rates in [0, 1],
// counts and the mission time never below 0.
TEST(Summary, EpisodeColumnsDeclareTheirRanges) {
  const auto range_of = [](const char* name) {
    for (const MetricColumn& c : episode_metric_columns()) {
      if (std::string(c.name) == name) return metric_range(c);
    }
    ADD_FAILURE() << name << " is not a column";
    return MetricRange::kAny;
  };
  for (const char* flag : {"success", "terminated", "truncated"}) {
    EXPECT_EQ(range_of(flag), MetricRange::kZeroOrOne) << flag;
  }
  for (const char* rate :
       {"on_time_rate", "on_time_rate_critical", "on_time_rate_urgent", "on_time_rate_standard"}) {
    EXPECT_EQ(range_of(rate), MetricRange::kUnitInterval) << rate;
  }
  for (const char* count : {"deaths", "delivered", "mission_time_s", "mean_latency_steps",
                            "distance_km", "energy_wh", "steps"}) {
    EXPECT_EQ(range_of(count), MetricRange::kNonNegative) << count;
  }
  EXPECT_EQ(range_of("episode_return"), MetricRange::kAny);
}

}  // namespace
}  // namespace uavmarl
