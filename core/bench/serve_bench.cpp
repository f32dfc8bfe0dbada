#include "core/bench/serve_bench.h"

#include <atomic>
#include <future>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/error.h"
#include "core/serve/http_client.h"
#include "core/serve/live_session.h"
#include "core/serve/load_test.h"
#include "core/serve/serve_runner.h"

namespace uavmarl {
namespace {

struct Sample {
  double get_p50 = 0, get_p99 = 0, post_p50 = 0, post_p99 = 0, requests_per_s = 0, steps_per_s = 0;
};

std::uint64_t steps_played(HttpClient& client) {
  return nlohmann::json::parse(client.get("/api/state").body)
      .at("steps_played")
      .get<std::uint64_t>();
}

Sample measure_once(const EnvConfig& env, const std::shared_ptr<const Scenario>& scenario,
                    const PolicyFactory& make_policy, const ServeBenchOptions& options) {
  ServeSettings settings = options.settings;
  settings.address = "127.0.0.1";
  settings.port = 0;
  settings.start_paused = false;
  LiveSession session(env, scenario, make_policy, settings);
  std::atomic<bool> stop{false};
  std::promise<int> bound;
  ServeRun run;
  run.session = &session;
  run.settings = settings;
  run.stop = &stop;
  run.on_listening = [&](const std::string&, int port) { bound.set_value(port); };
  std::thread server([&] { run_serve(run); });
  const int port = bound.get_future().get();

  LoadOptions load;
  load.port = port;
  load.connections = options.connections;
  load.requests = options.requests;
  for (const Facility& f : scenario->clinics()) load.clinics.push_back(f.name);
  HttpClient probe("127.0.0.1", port);
  const std::uint64_t steps_before = steps_played(probe);
  const auto start = std::chrono::steady_clock::now();
  // Rounds of the load until the window is long enough to count the clock's steps.
  LoadResult result;
  double wall_s = 0.0;
  double load_s = 0.0;
  do {
    LoadResult round = run_load(load);
    result.get_ms.insert(result.get_ms.end(), round.get_ms.begin(), round.get_ms.end());
    result.post_ms.insert(result.post_ms.end(), round.post_ms.begin(), round.post_ms.end());
    if (round.errors > 0 && result.errors == 0) result.first_error = round.first_error;
    result.errors += round.errors;
    load_s += round.wall_s;
    wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } while (wall_s < options.min_seconds && result.errors == 0);
  const std::uint64_t steps_after = steps_played(probe);
  stop = true;
  server.join();
  if (result.errors > 0) {
    throw RunError("bench serve: " + std::to_string(result.errors) +
                   " requests failed under load, the first: " + result.first_error);
  }
  Sample s;
  constexpr double kUsPerMs = 1000.0;
  s.get_p50 = kUsPerMs * quantile(result.get_ms, 0.50);
  s.get_p99 = kUsPerMs * quantile(result.get_ms, 0.99);
  s.post_p50 = kUsPerMs * quantile(result.post_ms, 0.50);
  s.post_p99 = kUsPerMs * quantile(result.post_ms, 0.99);
  s.requests_per_s = static_cast<double>(result.get_ms.size() + result.post_ms.size()) / load_s;
  s.steps_per_s = static_cast<double>(steps_after - steps_before) / wall_s;
  return s;
}

}  // namespace

std::vector<BenchRow> bench_serve(const EnvConfig& env, std::shared_ptr<const Scenario> scenario,
                                  const PolicyFactory& make_policy,
                                  const ServeBenchOptions& options) {
  std::vector<Sample> samples;
  for (int r = 0; r < options.repeats; ++r) {
    samples.push_back(measure_once(env, scenario, make_policy, options));
  }
  const int n = env.fleet_size;
  const int c = options.connections;
  auto row = [&](const char* name, const char* unit, double Sample::*field, double ratio_to) {
    BenchRow out{"serve", name, n, c, 0, 0, 0, 0, unit, 0};
    std::vector<double> values;
    for (const Sample& s : samples) values.push_back(s.*field);
    fill_statistics(out, values);
    out.ratio = ratio_to > 0 ? out.median / ratio_to : 0.0;
    return out;
  };
  return {
      row("get_state_p50", "us", &Sample::get_p50, 0),
      row("get_state_p99", "us", &Sample::get_p99, 0),
      row("post_request_p50", "us", &Sample::post_p50, 0),
      row("post_request_p99", "us", &Sample::post_p99, 0),
      row("requests", "requests/s", &Sample::requests_per_s, 0),
      row("live_sim_steps", "steps/s", &Sample::steps_per_s, options.settings.steps_per_second)};
}

}  // namespace uavmarl
