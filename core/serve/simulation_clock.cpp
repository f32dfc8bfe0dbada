#include "core/serve/simulation_clock.h"

#include <algorithm>
#include <cmath>

#include "core/serve/clock_limits.h"

namespace uavmarl {
namespace {

using Clock = std::chrono::steady_clock;

// While paused the clock looks again this often, so resume takes effect promptly.
constexpr auto kPausedPoll = std::chrono::milliseconds(20);
// Behind by more than this, the clock forgets the missed ticks.
constexpr auto kMaxLag = std::chrono::seconds(1);

}  // namespace

Clock::duration SimulationClock::period(double steps_per_second) {
  // Clamped first: 1 / x seconds for a tiny x is more nanoseconds than the clock's integer
  // holds, and the overflowed period ticked without pause. NaN goes to the slowest pace.
  const double pace =
      std::isnan(steps_per_second)
          ? kSlowestStepsPerSecond
          : std::clamp(steps_per_second, kSlowestStepsPerSecond, kFastestStepsPerSecond);
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / pace));
}

SimulationClock::SimulationClock(boost::asio::io_context& io, ServeSession& session,
                                 StatePublisher& publisher)
    : timer_(io), session_(session), publisher_(publisher) {}

void SimulationClock::start() {
  next_ = Clock::now() + period(session_.steps_per_second());
  schedule();
}

void SimulationClock::stop() {
  stopped_ = true;
  timer_.cancel();
}

void SimulationClock::schedule() {
  timer_.expires_at(next_);
  timer_.async_wait([this](const boost::system::error_code& error) {
    if (!error && !stopped_) on_tick();
  });
}

void SimulationClock::on_tick() {
  const auto now = Clock::now();
  if (!session_.running()) {
    next_ = now + std::min<Clock::duration>(kPausedPoll, period(session_.steps_per_second()));
    schedule();
    return;
  }
  if (session_.tick()) {
    ++ticks_;
    publisher_.refresh();
  }
  next_ += period(session_.steps_per_second());
  if (next_ < now - kMaxLag) next_ = now;
  schedule();
}

}  // namespace uavmarl
