// The clock's period stays within its slowest and fastest pace (core/serve/clock_limits.h):
// 1e-11 steps/s overflowed the conversion to nanoseconds and the clock ticked without pause.
#include "core/serve/simulation_clock.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/serve/clock_limits.h"

namespace uavmarl {
namespace {

using namespace std::chrono_literals;

TEST(SimulationClock, PeriodIsClampedToTheSlowestAndFastestPace) {
  EXPECT_EQ(SimulationClock::period(2.0), 500ms);
  EXPECT_EQ(SimulationClock::period(kFastestStepsPerSecond), 1ms);
  EXPECT_EQ(SimulationClock::period(kSlowestStepsPerSecond), 100s);
  for (const double pace : {1e-11, 1e-300, 0.0, -1.0, std::nan("")}) {
    EXPECT_EQ(SimulationClock::period(pace), 100s) << pace;
  }
  EXPECT_EQ(SimulationClock::period(1e12), 1ms);
  EXPECT_EQ(SimulationClock::period(std::numeric_limits<double>::infinity()), 1ms);
  EXPECT_FALSE(steps_per_second_allowed(std::nan("")));
  EXPECT_TRUE(steps_per_second_allowed(0.01));
  EXPECT_FALSE(steps_per_second_allowed(0.0099));
}

}  // namespace
}  // namespace uavmarl
