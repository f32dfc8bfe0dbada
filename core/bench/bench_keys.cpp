#include "core/bench/bench_keys.h"

#include "core/config/field_binding.h"
#include "core/nn/hidden_sizes.h"

namespace uavmarl {
namespace {

const config::FieldBindings<BenchSettings>& bench_bindings() {
  using namespace config;
  static const FieldBindings<BenchSettings> b = [] {
    FieldBindings<BenchSettings> b;
    b.bind(
        integer_field("repeats", "runs", "Repeated measurements per figure; the median is reported")
            .at_least(1)
            .with_alias("repeats"),
        &BenchSettings::repeats);
    b.bind(integer_field("env_steps", "steps",
                         "Steps of every environment per measurement (bench env)")
               .at_least(1),
           &BenchSettings::env_steps);
    b.bind(integer_field("envs", "environments", "Environments stepped together (bench env)")
               .at_least(1),
           &BenchSettings::envs);
    b.bind(real_field("train_seconds", "s", "Training time per measurement (bench train)")
               .at_least(0.0),
           &BenchSettings::train_seconds);
    b.bind(count_field("osm_nodes", "nodes",
                       "Nodes of the synthetic OpenStreetMap extract (bench osm)")
               .at_least(1),
           &BenchSettings::osm_nodes);
    b.bind(integer_field("nn_minibatch", "samples",
                         "Minibatch of the SGD step and the products (bench nn); 128 is RLlib's "
                         "PPO default, 512 ppo's own")
               .at_least(1),
           &BenchSettings::nn_minibatch);
    b.bind(string_field("nn_hidden",
                        "Hidden layer sizes of the actor and critic (bench nn), as the "
                        "algorithms' hidden keys: the paper's network by default; the network "
                        "at hand to see which precision pays for it"),
           &BenchSettings::nn_hidden, HiddenSizesCodec{});
    b.bind(string_field("algorithms",
                        "Comma-separated algorithms to measure (bench train); empty: every "
                        "registered one"),
           &BenchSettings::algorithms);
    b.bind(integer_field("serve_connections", "connections",
                         "Concurrent client connections (bench serve)")
               .in_range(1, 256),
           &BenchSettings::serve_connections);
    b.bind(integer_field("serve_requests", "requests",
                         "Requests per round, over all connections (bench serve)")
               .at_least(1),
           &BenchSettings::serve_requests);
    b.bind(real_field("serve_seconds", "s",
                      "Rounds repeat until a measurement lasts this long (bench serve)")
               .at_least(0.0),
           &BenchSettings::serve_seconds);
    return b;
  }();
  return b;
}

}  // namespace

void declare_bench_keys(config::Schema& schema) {
  bench_bindings().declare(schema, "bench", BenchSettings{});
}

BenchSettings bench_settings_from(const config::Config& config) {
  return bench_bindings().read(config, "bench");
}

}  // namespace uavmarl
