#include "core/serve/serve_keys.h"

#include <boost/asio/ip/address.hpp>

#include "core/error.h"

namespace uavmarl {

void declare_serve_keys(config::Schema& schema) {
  schema.add(config::string_key("serve.address", "127.0.0.1",
                                "Address to listen on; anything but loopback must be asked for "
                                "(0.0.0.0 = every interface)"));
  schema.add(config::integer_key("serve.port", 8080, "",
                                 "TCP port; 0 = any free port (the bound one is printed)")
                 .in_range(0, 65535)
                 .with_alias("port"));
  schema.add(config::real_key("serve.steps_per_second", 2.0, "steps/s",
                              "Simulated steps per wall-clock second of the live simulation")
                 .above(0)
                 .at_most(1000));
  schema.add(config::integer_key("serve.seed", 0, "",
                                 "Seed of the first live episode; later episodes take the next")
                 .at_least(0));
  schema.add(config::choice_key("serve.arrivals", "on", {"on", "off"},
                                "Random task arrivals; off: only operators (and clinic restocks) "
                                "create tasks"));
  schema.add(config::choice_key("serve.episode_end", "reset", {"reset", "pause"},
                                "When a live episode ends: reset with the next seed, or pause "
                                "until a reset is asked for"));
  schema.add(config::bool_key("serve.start_paused", false,
                              "Start the live simulation (or the replay) paused"));
  schema.add(config::integer_key("serve.max_body_bytes", 16384, "bytes",
                                 "Largest request body accepted; larger ones get 413")
                 .in_range(64, 1 << 24));
  schema.add(config::real_key("serve.timeout_s", 10.0, "s",
                              "A client that sends no complete request for this long is "
                              "disconnected")
                 .above(0)
                 .at_most(3600));
  schema.add(config::integer_key("serve.trail_steps", 12, "steps",
                                 "Recent cells of each UAV kept for the page's trails")
                 .in_range(0, 1000));
}

ServeSettings serve_settings_from(const config::Config& config) {
  ServeSettings s;
  s.address = config.get_string("serve.address");
  boost::system::error_code error;
  boost::asio::ip::make_address(s.address, error);
  if (error) {
    throw UsageError("serve.address: '" + s.address +
                     "' is not an IPv4 or IPv6 address (e.g. 127.0.0.1, ::1, 0.0.0.0)");
  }
  s.port = config.get_int("serve.port");
  s.steps_per_second = config.get_real("serve.steps_per_second");
  s.seed = static_cast<std::uint64_t>(config.get_int("serve.seed"));
  s.arrivals = config.get_string("serve.arrivals") == "on";
  s.episode_end =
      config.get_string("serve.episode_end") == "pause" ? EpisodeEnd::kPause : EpisodeEnd::kReset;
  s.start_paused = config.get_bool("serve.start_paused");
  s.max_body_bytes = config.get_int("serve.max_body_bytes");
  s.timeout_s = config.get_real("serve.timeout_s");
  s.trail_steps = config.get_int("serve.trail_steps");
  return s;
}

}  // namespace uavmarl
