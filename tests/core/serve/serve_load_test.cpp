// A bounded load on a running server: 20,000 requests from 16 connections, one in ten a
// POST /api/requests, while the live simulation steps. No request may fail; the
// latencies are printed (speed is measured by `uavmarl bench serve`, not asserted here).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/serve/http_client.h"
#include "core/serve/load_test.h"
#include "tests/core/serve/test_server.h"

namespace uavmarl {
namespace {

TEST(ServeLoad, TwentyThousandMixedRequestsFromSixteenConnectionsAllSucceed) {
  ServeSettings settings = test::quiet_settings();
  settings.start_paused = false;
  settings.arrivals = true;
  settings.steps_per_second = 10.0;
  EnvConfig env = test::small_env();
  env.fleet_size = 8;
  env.max_active = 10;
  test::TestServer server(test::greedy_session(env, settings), settings);
  LoadOptions load;
  load.port = server.port();
  load.connections = 16;
  load.requests = 20000;
  load.clinics = {"CHU Saint-Pierre", "CHU Brugmann", "Clinique Saint-Jean"};
  HttpClient probe("127.0.0.1", server.port());
  const auto steps_before = nlohmann::json::parse(probe.get("/api/state").body)["steps_played"];
  const LoadResult result = run_load(load);
  const auto steps_after = nlohmann::json::parse(probe.get("/api/state").body)["steps_played"];
  EXPECT_EQ(result.errors, 0) << result.first_error;
  EXPECT_EQ(result.get_ms.size() + result.post_ms.size(), 20000u);
  EXPECT_EQ(result.accepted + result.full, static_cast<std::int64_t>(result.post_ms.size()));
  EXPECT_GT(result.accepted, 0);
  EXPECT_GT(steps_after.get<int>(), steps_before.get<int>());  // the clock kept stepping
  std::printf(
      "load: %zu GET /api/state p50 %.3f ms p99 %.3f ms; %zu POST /api/requests p50 %.3f ms "
      "p99 %.3f ms (%lld accepted, %lld full); %.0f requests/s; %d steps meanwhile\n",
      result.get_ms.size(), quantile(result.get_ms, 0.5), quantile(result.get_ms, 0.99),
      result.post_ms.size(), quantile(result.post_ms, 0.5), quantile(result.post_ms, 0.99),
      static_cast<long long>(result.accepted), static_cast<long long>(result.full),
      (result.get_ms.size() + result.post_ms.size()) / result.wall_s,
      steps_after.get<int>() - steps_before.get<int>());
}

TEST(ServeLoad, QuantileIsTheNearestRank) {
  EXPECT_EQ(quantile({5, 1, 4, 2, 3}, 0.5), 3);
  EXPECT_EQ(quantile({5, 1, 4, 2, 3}, 0.99), 5);
  EXPECT_EQ(quantile({5, 1, 4, 2, 3}, 0.0), 1);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

}  // namespace
}  // namespace uavmarl
