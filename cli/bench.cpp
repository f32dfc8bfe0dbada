// `uavmarl bench SUITE`: measured throughput, medians of repeated runs, printed as a
// table and, with --out, written to /bench. Suites: env, nn, train, osm, serve.
#include <cstdio>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/registry_setup.h"
#include "core/bench/bench_keys.h"
#include "core/bench/bench_writer.h"
#include "core/bench/env_bench.h"
#include "core/bench/nn_bench.h"
#include "core/bench/osm_bench.h"
#include "core/bench/serve_bench.h"
#include "core/bench/train_bench.h"
#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/exec/threads.h"
#include "core/io/atomic_file.h"
#include "core/nn/hidden_sizes.h"
#include "core/nn/precision.h"
#include "core/results/run_metadata.h"
#include "core/serve/serve_keys.h"
#include "core/serve/serve_policy.h"

namespace uavmarl::cli {
namespace {

const CommandOptions kBenchOptions{
    .switches = {{"overwrite", "replace an existing --out file"}},
    .values = {{"checkpoint", "FILE", "bench serve: drive the live simulation with this policy"}}};

void print_rows(const std::vector<BenchRow>& rows) {
  std::printf("  %-28s %5s %7s %16s %16s %16s %8s\n", "figure", "N", "threads", "median", "min",
              "max", "ratio");
  for (const BenchRow& r : rows) {
    // Latencies in us, rates in the millions, import times (bench osm) in s.
    const int decimals = r.unit == "s" ? 2 : r.median < 1000 ? 1 : 0;
    std::printf("  %-28s %5d %7d %16.*f %16.*f %16.*f %8.2f  %s\n", r.name.c_str(), r.fleet_size,
                r.threads, decimals, r.median, decimals, r.min, decimals, r.max, r.ratio,
                r.unit.c_str());
  }
}

// "a2c,ppo" -> {"a2c", "ppo"}, checked against the registry; empty: all, ppo first.
std::vector<std::string> algorithms_to_bench(const Registry& registry, const std::string& list) {
  std::vector<std::string> names;
  if (list.empty()) {
    if (registry.has_algorithm("ppo")) names.push_back("ppo");
    for (const AlgorithmEntry* entry : registry.algorithms()) {
      if (entry->name != "ppo") names.push_back(entry->name);
    }
    return names;
  }
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    if (!registry.has_algorithm(name)) {
      throw UsageError("--bench.algorithms: unknown algorithm '" + name +
                       "'; available algorithms are: " + registry.algorithm_names());
    }
    names.push_back(name);
    start = comma + 1;
  }
  return names;
}

// The serve suite: the live simulation driven by --policy or --checkpoint, under load.
std::vector<BenchRow> bench_serve_suite(const Registry& registry, const ParsedCommandLine& parsed,
                                        const EnvConfig& env, const BenchSettings& settings) {
  const auto scenario = Scenario::load(env);
  const ServePolicy policy =
      serve_policy(registry, parsed.config, env, scenario, parsed.value("checkpoint").value_or(""));
  ServeBenchOptions options;
  options.repeats = settings.repeats;
  options.connections = settings.serve_connections;
  options.requests = settings.serve_requests;
  options.min_seconds = settings.serve_seconds;
  options.settings = serve_settings_from(parsed.config);
  std::printf(
      "bench serve: rounds of %d requests from %d connections (1 in 10 a POST /api/requests, "
      "the rest GET /api/state) for at least %g s, while the live simulation runs %s at %g "
      "steps/s, N = %d UAVs; median of %d runs (threads = connections; ratio: achieved "
      "steps/s to the asked pace)\n",
      options.requests, options.connections, options.min_seconds, policy.name.c_str(),
      options.settings.steps_per_second, env.fleet_size, options.repeats);
  return bench_serve(env, scenario, policy.make, options);
}

}  // namespace

namespace {
const std::string kSuites = "env, nn, train, osm, serve";
}  // namespace

int run_bench(const Args& args) {
  const bool has_suite = !args.empty() && !args[0].starts_with("-");
  const std::string suite = has_suite ? args[0] : "";
  const Args rest(args.begin() + (has_suite ? 1 : 0), args.end());
  const Registry& registry = registry_for(rest);
  config::Schema schema = run_schema(registry);
  declare_bench_keys(schema);
  declare_serve_keys(schema);
  const ParsedCommandLine parsed = parse_command_line(schema, "bench", rest, kBenchOptions);
  if (parsed.help || suite.empty()) {
    std::fputs(("usage: uavmarl bench SUITE [OPTIONS]   suites: " + kSuites + "\n\n").c_str(),
               parsed.help ? stdout : stderr);
    if (!parsed.help) throw UsageError("bench: name a suite; suites are: " + kSuites);
    std::fputs(help_text(schema, "bench", {"bench", "run", "serve"}, kBenchOptions).c_str(),
               stdout);
    return kExitOk;
  }
  if (suite != "env" && suite != "nn" && suite != "train" && suite != "osm" && suite != "serve") {
    throw UsageError("bench: unknown suite '" + suite + "'; suites are: " + kSuites);
  }
  if (parsed.value("checkpoint") && suite != "serve") {
    throw UsageError("bench: --checkpoint is for the serve suite only");
  }

  const EnvConfig env = env_config_from(parsed.config);
  const config::RunSettings run = config::run_settings_from(parsed.config);
  const BenchSettings settings = bench_settings_from(parsed.config);
  std::optional<h5::AtomicOutputFile> out;
  if (!run.out.empty()) {
    out.emplace(run.out, parsed.has_switch("overwrite") ? h5::ExistingFile::kReplace
                                                        : h5::ExistingFile::kRefuse);
  }
  const int all_threads = resolve_thread_count(run.threads);
  std::vector<BenchRow> rows;
  if (suite == "env") {
    EnvBenchOptions options;
    options.thread_counts =
        all_threads > 1 ? std::vector<int>{1, all_threads} : std::vector<int>{1};
    options.envs = settings.envs;
    options.steps_per_repeat = settings.env_steps;
    options.repeats = settings.repeats;
    std::printf(
        "bench env: simulator steps with observations, random actions, %d environments, "
        "median of %d runs (ratio: speed-up over 1 thread; for the phase_ rows, one thread's time "
        "per environment step in each phase of the step and its share)\n",
        options.envs, options.repeats);
    rows = bench_env(env, options);
  } else if (suite == "serve") {
    rows = bench_serve_suite(registry, parsed, env, settings);
  } else if (suite == "train") {
    TrainBenchOptions options;
    options.algorithms = algorithms_to_bench(registry, settings.algorithms);
    options.repeats = settings.repeats;
    options.seconds_per_repeat = settings.train_seconds;
    options.threads = all_threads;
    std::printf(
        "bench train: sampling and learning, N = %d UAVs, steps counted per UAV action, hidden "
        "512-256-128, %d threads, median of %d runs of %.1f s (ratio: to ppo)\n",
        env.fleet_size, all_threads, options.repeats, options.seconds_per_repeat);
    rows = bench_train(registry, parsed.config, options);
  } else if (suite == "osm") {
    const OsmBenchOptions options{settings.osm_nodes, settings.repeats, all_threads};
    std::printf(
        "bench osm: scenario --osm on a synthetic extract of %lld nodes (XML, then PBF), %d "
        "threads, median of %d runs in s (ratio: to the %.0f s target)\n",
        static_cast<long long>(options.nodes), all_threads, options.repeats, kOsmImportTarget_s);
    rows = bench_osm(env, options);
  } else {
    NnBenchOptions options;
    options.repeats = settings.repeats;
    options.minibatch = settings.nn_minibatch;
    options.hidden = settings.nn_hidden;
    options.threads = all_threads;
    const nn::CpuFeatures& cpu = nn::detected_cpu_features();
    options.precisions = supported_precisions(cpu);
    std::string precisions;
    for (nn::Precision p : options.precisions) {
      precisions += precisions.empty() ? "" : ", ";
      precisions += nn::precision_name(p);
    }
    std::printf(
        "bench nn: PPO's SGD on 48 -> %s actor and critic, minibatch %d, 1 and %d threads, "
        "median of %d runs (ratio: share of the best product of its precision measured here, "
        "ours or oneDNN's)\n"
        "  precisions: %s (nn.precision resolves to %s; cpu_isa %s, oneDNN %s)\n",
        format_hidden_sizes(options.hidden).c_str(), options.minibatch, all_threads,
        options.repeats, precisions.c_str(), nn::precision_name(nn::precision_from(parsed.config)),
        cpu.isa().c_str(), nn::onednn_version().c_str());
    rows = bench_nn(options);
  }
  print_rows(rows);
  if (out) {
    write_run_metadata(out->file(), {parsed.command_line, parsed.config.to_ini(), "bench-" + suite,
                                     static_cast<uint64_t>(run.seed), all_threads,
                                     nn::precision_name(nn::precision_from(parsed.config))});
    write_bench(out->file(), rows);
    out->commit();
    std::printf("results: %s\n", run.out.c_str());
  }
  return kExitOk;
}

}  // namespace uavmarl::cli
