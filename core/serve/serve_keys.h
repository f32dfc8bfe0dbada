// Keys of `uavmarl serve` (serve.*): where it listens, how fast the live simulation runs,
// which seed it starts from, whether random arrivals create tasks, and the limits that
// keep a misbehaving client from holding the server (body size, idle time).
//
// Keys: serve.address, serve.port, serve.steps_per_second, serve.seed, serve.arrivals
// (on|off), serve.episode_end (reset|pause), serve.start_paused, serve.max_body_bytes,
// serve.timeout_s, serve.trail_steps, and the limits of core/serve/API.md "Limits":
// serve.max_connections, serve.max_streams, serve.connection_lifetime_s,
// serve.stream_idle_s, serve.stream_lifetime_s, serve.stream_queue_bytes,
// serve.allowed_hosts.
#pragma once

#include <cstdint>
#include <string>

#include "core/config/config.h"
#include "core/config/schema.h"

namespace uavmarl {

void declare_serve_keys(config::Schema& schema);

enum class EpisodeEnd { kReset, kPause };

struct ServeSettings {
  std::string address = "127.0.0.1";
  int port = 8080;
  double steps_per_second = 2.0;
  std::uint64_t seed = 0;
  bool arrivals = true;
  EpisodeEnd episode_end = EpisodeEnd::kReset;
  bool start_paused = false;
  std::int64_t max_body_bytes = 16384;
  double timeout_s = 10.0;
  int trail_steps = 12;
  int max_connections = 128;                  // open at once, event streams included; beyond: 503
  int max_streams = 32;                       // event streams open at once; beyond: 503
  double connection_lifetime_s = 600.0;       // a kept-alive connection is closed after this
  double stream_idle_s = 300.0;               // a stream that got no event for this long is closed
  double stream_lifetime_s = 3600.0;          // a stream is closed this long after it opened
  std::int64_t stream_queue_bytes = 8 << 20;  // a stream's unsent events beyond: dropped
  std::string allowed_hosts;  // comma-separated host names accepted besides loopback
};

// Throws UsageError naming serve.address when it is not an IPv4 or IPv6 address.
ServeSettings serve_settings_from(const config::Config& config);

}  // namespace uavmarl
