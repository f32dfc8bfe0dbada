// Advances a served simulation at serve.steps_per_second of wall-clock time on the
// server's own thread: one tick per period, scheduled from the previous deadline so the
// pace does not drift. A tick that comes late (the policy took longer than a period) is
// followed at once by the next, so a slow policy runs as fast as it can; after a long
// stall the clock restarts from now instead of bursting to catch up.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cstdint>

#include "core/serve/serve_session.h"
#include "core/serve/state_publisher.h"

namespace uavmarl {

class SimulationClock {
 public:
  SimulationClock(boost::asio::io_context& io, ServeSession& session, StatePublisher& publisher);
  void start();
  void stop();
  std::uint64_t ticks() const { return ticks_; }
  // The time between two ticks at STEPS_PER_SECOND, taken into [kSlowestStepsPerSecond,
  // kFastestStepsPerSecond] (clock_limits.h) first, so it is always positive and finite.
  static std::chrono::steady_clock::duration period(double steps_per_second);

 private:
  void schedule();
  void on_tick();

  boost::asio::steady_timer timer_;
  ServeSession& session_;
  StatePublisher& publisher_;
  std::chrono::steady_clock::time_point next_;
  std::uint64_t ticks_ = 0;
  bool stopped_ = false;
};

}  // namespace uavmarl
