#include "core/bench/bench_keys.h"

namespace uavmarl {

void declare_bench_keys(config::Schema& schema) {
  schema.add(config::integer_key("bench.repeats", 5, "runs",
                                 "Repeated measurements per figure; the median is reported")
                 .at_least(1)
                 .with_alias("repeats"));
  schema.add(config::integer_key("bench.env_steps", 4000, "steps",
                                 "Steps of every environment per measurement (bench env)")
                 .at_least(1));
  schema.add(config::integer_key("bench.envs", 64, "environments",
                                 "Environments stepped together (bench env)")
                 .at_least(1));
  schema.add(config::real_key("bench.train_seconds", 2.0, "s",
                              "Training time per measurement (bench train)")
                 .at_least(0.0));
  schema.add(config::count_key("bench.osm_nodes", 1'000'000, "nodes",
                               "Nodes of the synthetic OpenStreetMap extract (bench osm)")
                 .at_least(1));
  schema.add(config::string_key("bench.algorithms", "",
                                "Comma-separated algorithms to measure (bench train); empty: "
                                "every registered one"));
  schema.add(config::integer_key("bench.serve_connections", 16, "connections",
                                 "Concurrent client connections (bench serve)")
                 .in_range(1, 256));
  schema.add(config::integer_key("bench.serve_requests", 20000, "requests",
                                 "Requests per round, over all connections (bench serve)")
                 .at_least(1));
  schema.add(config::real_key("bench.serve_seconds", 5.0, "s",
                              "Rounds repeat until a measurement lasts this long (bench serve)")
                 .at_least(0.0));
}

BenchSettings bench_settings_from(const config::Config& config) {
  BenchSettings s;
  s.repeats = config.get_int("bench.repeats");
  s.env_steps = config.get_int("bench.env_steps");
  s.envs = config.get_int("bench.envs");
  s.train_seconds = config.get_real("bench.train_seconds");
  s.algorithms = config.get_string("bench.algorithms");
  s.osm_nodes = config.get_count("bench.osm_nodes");
  s.serve_connections = config.get_int("bench.serve_connections");
  s.serve_requests = config.get_int("bench.serve_requests");
  s.serve_seconds = config.get_real("bench.serve_seconds");
  return s;
}

}  // namespace uavmarl
