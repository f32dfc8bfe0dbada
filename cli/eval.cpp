// `uavmarl eval`: E episodes of a registered policy on one configuration, in parallel,
// written atomically to one HDF5 file (/scenario, /eval/...), then a short table.
#include <cstdio>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/registry_setup.h"
#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/eval/report.h"
#include "core/exec/interrupt.h"
#include "core/exec/progress.h"
#include "core/exec/threads.h"
#include "core/run/eval_job.h"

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
  const config::RunSettings run = config::run_settings_from(parsed.config);
  InterruptWatch interrupt;
  ProgressReporter progress(stderr, run.log_every_s, run.quiet);
  EvalJob job;
  job.registry = &registry;
  job.config = &parsed.config;
  job.command_line = parsed.command_line;
  job.checkpoint = parsed.value("checkpoint").value_or("");
  job.existing =
      parsed.has_switch("overwrite") ? h5::ExistingFile::kReplace : h5::ExistingFile::kRefuse;
  job.threads = resolve_thread_count(run.threads);
  job.stop = interrupt.flag();
  job.progress = &progress;
  const EvalJobResult result = run_eval_job(job);
  const int episodes = static_cast<int>(config::eval_settings_from(parsed.config).episodes);
  if (result.end == JobEnd::kInterrupted) {
    std::fprintf(stderr, "uavmarl: interrupted after %zu of %d episodes; no result written\n",
                 result.eval.episodes.size(), episodes);
    return kExitInterrupted;
  }
  const EnvConfig env = env_config_from(parsed.config);
  std::printf("%s: %d episodes, N = %d UAVs, arrival rate %g, seed %d, %s (%.2f s on %d threads)\n",
              result.policy.c_str(), episodes, env.fleet_size, env.arrival_rate, run.seed,
              result.scenario_origin.c_str(), result.eval.wall_s, job.threads);
  std::fputs(format_eval_table(summarise_evaluation(result.eval, env.fleet_size)).c_str(), stdout);
  std::printf("results: %s\n", result.out_path.c_str());
  return kExitOk;
}

}  // namespace uavmarl::cli
