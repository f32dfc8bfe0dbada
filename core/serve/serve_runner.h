// Runs a served session until told to stop: one io_context on the calling thread owns the
// session, the HTTP server and the clock, so the simulation and every request are
// handled in turn and every answer sees one consistent state. `uavmarl serve`, the
// tests and `uavmarl bench serve` all run it.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "core/serve/serve_keys.h"
#include "core/serve/serve_session.h"

namespace uavmarl {

struct ServeRun {
  ServeSession* session = nullptr;
  ServeSettings settings;
  std::string token;                        // empty: POSTs need none
  const std::atomic<bool>* stop = nullptr;  // polled; set it to stop
  // Called once listening, with the bound address and port.
  std::function<void(const std::string& address, int port)> on_listening;
};

// Throws UsageError when it cannot listen. Returns the ticks the clock played.
std::uint64_t run_serve(const ServeRun& run);

}  // namespace uavmarl
