// `uavmarl eval`: E episodes of a registered policy on one configuration, in parallel,
// written atomically to one HDF5 file (/scenario, /eval/...), then a short table.
#include <cstdio>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/registry_setup.h"
#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/eval/evaluator.h"
#include "core/eval/report.h"
#include "core/exec/interrupt.h"
#include "core/exec/progress.h"
#include "core/exec/threads.h"
#include "core/io/atomic_file.h"
#include "core/results/eval_writer.h"
#include "core/results/run_metadata.h"
#include "core/results/scenario_writer.h"
#include "core/train/checkpoint_policy.h"
#include "core/train/train_keys.h"

namespace uavmarl::cli {
namespace {

const CommandOptions kEvalOptions{
    .switches = {overwrite_switch()},
    .values = {{"checkpoint", "FILE",
                "evaluate the policy trained into FILE (a result of uavmarl train)"}}};

}  // namespace

int run_eval(const Args& args) {
  Registry& registry = registry_for(args);
  const config::Schema schema = run_schema(registry);
  const ParsedCommandLine parsed = parse_command_line(schema, "eval", args, kEvalOptions);
  if (parsed.help) {
    std::fputs(help_text(schema, "eval", {}, kEvalOptions).c_str(), stdout);
    return kExitOk;
  }
  const EnvConfig env = env_config_from(parsed.config);
  const config::RunSettings run = config::run_settings_from(parsed.config);
  const config::EvalSettings settings = config::eval_settings_from(parsed.config);
  const auto scenario = Scenario::load(env);
  const std::optional<std::string> checkpoint = parsed.value("checkpoint");
  LoadedCheckpoint trained;
  std::string policy_name;
  PolicyFactory make_policy;
  if (checkpoint) {
    trained = load_checkpoint(*checkpoint, registry, schema, env, scenario);
    policy_name = trained.algorithm;
    make_policy = [&](const PolicyContext& c) {
      return trained.trained->make_policy(c.stochastic);
    };
  } else {
    const PolicyEntry& policy = registry.policy(settings.policy);
    policy_name = policy.name;
    make_policy = policy.make;
  }
  const std::string out_path = config::output_path(parsed.config, policy_name);
  // Claim the output first: a refused or unwritable path fails before any work.
  h5::AtomicOutputFile out(out_path, parsed.has_switch("overwrite") ? h5::ExistingFile::kReplace
                                                                    : h5::ExistingFile::kRefuse);
  InterruptWatch interrupt;
  ProgressReporter progress(stderr, run.log_every_s, run.quiet);
  EvaluationOptions options;
  options.episodes = static_cast<int>(settings.episodes);
  options.record = static_cast<int>(settings.record_episodes);
  options.seed = static_cast<uint64_t>(run.seed);
  options.stochastic = settings.stochastic;
  options.stop = interrupt.flag();
  options.on_progress = [&](int done, int total) {
    progress.report("eval " + policy_name + ": " + std::to_string(done) + "/" +
                        std::to_string(total) + " episodes",
                    false);
  };
  const int threads = resolve_thread_count(run.threads);
  const EvaluationResult result =
      run_with_threads(threads, [&] { return evaluate(env, scenario, make_policy, options); });
  progress.finish();
  if (result.interrupted) {
    std::fprintf(stderr, "uavmarl: interrupted after %zu of %d episodes; no result written\n",
                 result.episodes.size(), options.episodes);
    return kExitInterrupted;
  }

  write_run_metadata(out.file(), {parsed.command_line, parsed.config.to_ini(), policy_name,
                                  static_cast<uint64_t>(run.seed), threads});
  write_scenario(out.file(), *scenario);
  write_eval(out.file(), result,
             {policy_name, checkpoint.value_or(""), settings.stochastic, env.fleet_size});
  out.commit();

  std::printf("%s: %d episodes, N = %d UAVs, arrival rate %g, seed %d, %s (%.2f s on %d threads)\n",
              policy_name.c_str(), options.episodes, env.fleet_size, env.arrival_rate, run.seed,
              scenario->origin().c_str(), result.wall_s, threads);
  std::fputs(format_eval_table(summarise_episodes(result.episodes, env.fleet_size)).c_str(),
             stdout);
  std::printf("results: %s\n", out_path.c_str());
  return kExitOk;
}

}  // namespace uavmarl::cli
