#include "tests/core/serve/test_server.h"

#include "tests/support/builtin_registry.h"

namespace uavmarl::test {

const Registry& serve_registry() { return builtin_registry(); }

ServeSettings quiet_settings() {
  ServeSettings s;
  s.port = 0;
  s.start_paused = true;
  s.arrivals = false;
  s.steps_per_second = 50.0;
  s.timeout_s = 0.3;
  s.max_body_bytes = 1024;
  return s;
}

EnvConfig small_env() {
  EnvConfig env;
  env.fleet_size = 4;
  env.max_active = 4;
  return env;
}

std::unique_ptr<ServeSession> greedy_session(const EnvConfig& env, const ServeSettings& settings) {
  return std::make_unique<LiveSession>(env, Scenario::load(env),
                                       serve_registry().policy("greedy").make, settings);
}

TestServer::TestServer(std::unique_ptr<ServeSession> session, const ServeSettings& settings,
                       const std::string& token)
    : session_(std::move(session)) {
  std::promise<int> bound;
  auto bound_port = bound.get_future();
  thread_ = std::thread([this, settings, token, &bound] {
    ServeRun run;
    run.session = session_.get();
    run.settings = settings;
    run.token = token;
    run.stop = &stop_;
    run.on_listening = [&bound](const std::string&, int port) { bound.set_value(port); };
    run_serve(run);
  });
  port_ = bound_port.get();
}

TestServer::~TestServer() {
  stop_ = true;
  thread_.join();
}

}  // namespace uavmarl::test
