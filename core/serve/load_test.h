// A bounded load on a running server: C connections, each a thread with one kept-alive
// HttpClient, sending R requests in all, mixed GET /api/state and POST /api/requests, and
// timing each. The API tests assert it sees no error; `uavmarl bench serve` reports its
// latencies (core/serve/README.md, "Speed").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace uavmarl {

struct LoadOptions {
  std::string host = "127.0.0.1";
  int port = 0;
  int connections = 16;
  int requests = 20000;              // in all
  int post_every = 10;               // every Nth request of a connection is a POST /api/requests
  std::string token;                 // sent as a bearer token when not empty
  std::vector<std::string> clinics;  // names the POSTs cycle through
};

struct LoadResult {
  std::vector<double> get_ms;   // latency of every GET /api/state, milliseconds
  std::vector<double> post_ms;  // of every POST /api/requests
  std::int64_t errors = 0;      // transport failures and answers other than 200, 201, 409
  std::string first_error;
  std::int64_t accepted = 0;  // POSTs answered 201
  std::int64_t full = 0;      // POSTs answered 409 (tasks.max_active active)
  double wall_s = 0.0;
};

LoadResult run_load(const LoadOptions& options);

// The Q-quantile (0..1) of SAMPLES by the nearest-rank rule; NaN when empty.
double quantile(std::vector<double> samples, double q);

}  // namespace uavmarl
