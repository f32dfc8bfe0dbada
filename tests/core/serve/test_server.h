// A `uavmarl serve` server in the test process: a session served by run_serve on its own
// thread at an ephemeral loopback port, stopped by the destructor. The tests talk to it
// over real sockets with HttpClient.
#pragma once

#include <atomic>
#include <future>
#include <memory>
#include <string>
#include <thread>

#include "core/env/env.h"
#include "core/policy.h"
#include "core/registry.h"
#include "core/serve/live_session.h"
#include "core/serve/serve_runner.h"

namespace uavmarl::test {

// The built-in algorithms and the default plug-ins (greedy, random).
const Registry& serve_registry();

// The settings the API tests start from: loopback, a free port, paused (so the state
// only changes when a test asks), arrivals off, short timeout.
ServeSettings quiet_settings();

// A small live configuration: 4 UAVs on the Brussels grid.
EnvConfig small_env();

class TestServer {
 public:
  TestServer(std::unique_ptr<ServeSession> session, const ServeSettings& settings,
             const std::string& token = "");
  ~TestServer();
  int port() const { return port_; }
  ServeSession& session() { return *session_; }

 private:
  std::unique_ptr<ServeSession> session_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  int port_ = 0;
};

// A greedy live session on ENV.
std::unique_ptr<ServeSession> greedy_session(const EnvConfig& env, const ServeSettings& settings);

}  // namespace uavmarl::test
