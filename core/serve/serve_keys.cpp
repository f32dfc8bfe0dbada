#include "core/serve/serve_keys.h"

#include <boost/asio/ip/address.hpp>

#include "core/config/field_binding.h"
#include "core/error.h"
#include "core/serve/clock_limits.h"

namespace uavmarl {

namespace {

// A seed: an integer key (>= 0) held as uint64.
struct SeedCodec {
  config::Value to_value(const std::uint64_t& seed) const {
    return static_cast<std::int64_t>(seed);
  }
  std::uint64_t from_value(const config::Value& value, const std::string&) const {
    return static_cast<std::uint64_t>(std::get<std::int64_t>(value));  // the schema: >= 0
  }
};

const config::FieldBindings<ServeSettings>& serve_bindings() {
  using namespace config;
  static const FieldBindings<ServeSettings> b = [] {
    FieldBindings<ServeSettings> b;
    b.bind(string_field("address",
                        "Address to listen on; anything but loopback must be asked for "
                        "(0.0.0.0 = every interface)"),
           &ServeSettings::address);
    b.bind(integer_field("port", "", "TCP port; 0 = any free port (the bound one is printed)")
               .in_range(0, 65535)
               .with_alias("port"),
           &ServeSettings::port);
    b.bind(real_field("steps_per_second", "steps/s",
                      "Simulated steps per wall-clock second of the live simulation (replay: "
                      "the starting speed); from 0.01 (one step per 100 s) to 1000")
               .in_range(kSlowestStepsPerSecond, kFastestStepsPerSecond),
           &ServeSettings::steps_per_second);
    b.bind(integer_field("seed", "", "Seed of the first live episode; later episodes take the next")
               .at_least(0),
           &ServeSettings::seed, SeedCodec{});
    b.bind(choice_field("arrivals", {"on", "off"},
                        "Random task arrivals; off: only operators (and clinic restocks) "
                        "create tasks"),
           &ServeSettings::arrivals, ChoiceCodec<bool>{{{true, "on"}, {false, "off"}}});
    b.bind(choice_field("episode_end", {"reset", "pause"},
                        "When a live episode ends: reset with the next seed, or pause "
                        "until a reset is asked for"),
           &ServeSettings::episode_end,
           ChoiceCodec<EpisodeEnd>{{{EpisodeEnd::kReset, "reset"}, {EpisodeEnd::kPause, "pause"}}});
    b.bind(bool_field("start_paused", "Start the live simulation (or the replay) paused"),
           &ServeSettings::start_paused);
    b.bind(integer_field("max_body_bytes", "bytes",
                         "Largest request body accepted; larger ones get 413")
               .in_range(64, 1 << 24),
           &ServeSettings::max_body_bytes);
    b.bind(real_field("timeout_s", "s",
                      "A client that sends no complete request for this long is disconnected")
               .above(0)
               .at_most(3600),
           &ServeSettings::timeout_s);
    b.bind(
        integer_field("trail_steps", "steps", "Recent cells of each UAV kept for the page's trails")
            .in_range(0, 1000),
        &ServeSettings::trail_steps);
    b.bind(integer_field("max_connections", "connections",
                         "Connections open at once, event streams included; one more is "
                         "answered 503 and closed")
               .in_range(1, 100000),
           &ServeSettings::max_connections);
    b.bind(integer_field("max_streams", "streams",
                         "Event streams (GET /api/events) open at once; one more is answered 503")
               .in_range(1, 100000),
           &ServeSettings::max_streams);
    b.bind(real_field("connection_lifetime_s", "s",
                      "A kept-alive connection older than this is closed after its next answer")
               .above(0)
               .at_most(86400),
           &ServeSettings::connection_lifetime_s);
    b.bind(real_field("stream_idle_s", "s",
                      "An event stream that got no event for this long is closed (a browser "
                      "reconnects and gets the whole state)")
               .above(0)
               .at_most(86400),
           &ServeSettings::stream_idle_s);
    b.bind(real_field("stream_lifetime_s", "s",
                      "An event stream is closed this long after it opened (a browser reconnects)")
               .above(0)
               .at_most(7 * 86400),
           &ServeSettings::stream_lifetime_s);
    b.bind(integer_field("stream_queue_bytes", "bytes",
                         "Events a stream may have queued unsent; a client that reads too slowly "
                         "to stay under it is dropped")
               .in_range(64 << 10, std::int64_t{1} << 30),
           &ServeSettings::stream_queue_bytes);
    b.bind(string_field("allowed_hosts",
                        "Comma-separated host names the server answers to besides loopback "
                        "names and addresses (the Host and Origin headers; DNS rebinding)"),
           &ServeSettings::allowed_hosts);
    return b;
  }();
  return b;
}

}  // namespace

void declare_serve_keys(config::Schema& schema) {
  serve_bindings().declare(schema, "serve", ServeSettings{});
}

ServeSettings serve_settings_from(const config::Config& config) {
  ServeSettings s = serve_bindings().read(config, "serve");
  boost::system::error_code error;
  boost::asio::ip::make_address(s.address, error);
  if (error) {
    throw UsageError("serve.address: '" + s.address +
                     "' is not an IPv4 or IPv6 address (e.g. 127.0.0.1, ::1, 0.0.0.0)");
  }
  return s;
}

}  // namespace uavmarl
