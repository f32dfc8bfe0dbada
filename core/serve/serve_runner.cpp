#include "core/serve/serve_runner.h"

#include <boost/asio/steady_timer.hpp>
#include <chrono>

#include "core/serve/http_server.h"
#include "core/serve/routes.h"
#include "core/serve/simulation_clock.h"
#include "core/serve/state_publisher.h"

namespace uavmarl {
namespace {

constexpr auto kStopPoll = std::chrono::milliseconds(20);

void watch_stop(boost::asio::steady_timer& timer, const std::atomic<bool>* stop,
                const std::function<void()>& on_stop) {
  timer.expires_after(kStopPoll);
  timer.async_wait([&timer, stop, on_stop](const boost::system::error_code& error) {
    if (error) return;
    if (stop && stop->load()) return on_stop();
    watch_stop(timer, stop, on_stop);
  });
}

}  // namespace

std::uint64_t run_serve(const ServeRun& run) {
  boost::asio::io_context io(1);
  StatePublisher publisher(*run.session);
  Routes routes(*run.session, publisher, run.token);
  HttpServer server(io, run.settings, routes, publisher);
  routes.serve_at({run.settings.address, server.port(), host_list(run.settings.allowed_hosts)});
  SimulationClock clock(io, *run.session, publisher);
  if (run.on_listening) run.on_listening(server.address(), server.port());
  clock.start();
  boost::asio::steady_timer stop_timer(io);
  watch_stop(stop_timer, run.stop, [&] {
    clock.stop();
    server.close();
    io.stop();
  });
  io.run();
  return clock.ticks();
}

}  // namespace uavmarl
