// `uavmarl train --algo NAME`: trains one algorithm on one configuration into one HDF5
// file (core/run/train_job.h); `--resume FILE` continues an interrupted run.
#include <cstdio>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/registry_setup.h"
#include "core/config/run_keys.h"
#include "core/error.h"
#include "core/eval/report.h"
#include "core/exec/interrupt.h"
#include "core/exec/threads.h"
#include "core/run/train_job.h"

namespace uavmarl::cli {
namespace {

const CommandOptions kTrainOptions{
    .switches = {overwrite_switch()},
    .values = {{"resume", "FILE",
                "continue the interrupted run whose result is FILE (NAME.h5, or its .partial "
                "or .ckpt), with its own configuration; with --overwrite when that run itself "
                "was started with --overwrite over a finished NAME.h5"}}};

// A resumed run keeps its configuration: only how it runs may change.
void check_resume_options(const ParsedCommandLine& parsed) {
  static const char* kAllowed[] = {"run.threads", "run.quiet", "run.log_every"};
  if (!parsed.config_files.empty() || !parsed.presets.empty() || parsed.has_switch("overwrite")) {
    throw UsageError(
        "--resume continues a run with its own configuration; --config, --preset "
        "and --overwrite cannot be combined with it");
  }
  for (const auto& key : parsed.config.schema().keys()) {
    if (parsed.config.is_default(key.name)) continue;
    bool allowed = false;
    for (const char* name : kAllowed) allowed = allowed || key.name == name;
    if (!allowed) {
      throw UsageError("--resume continues a run with its own configuration; --" + key.name +
                       " cannot be changed (allowed with --resume: --threads, --quiet, "
                       "--log-every)");
    }
  }
}

void print_result(const TrainJobResult& r) {
  const TrainProgress& p = r.progress;
  std::printf("%s: %lld iterations, %lld env steps, %lld agent steps in %.1f s; N = %d UAVs\n",
              r.algorithm.c_str(), static_cast<long long>(p.iterations),
              static_cast<long long>(p.env_steps), static_cast<long long>(p.agent_steps), p.wall_s,
              r.fleet_size);
  std::printf("final evaluation, %zu episodes:\n", r.eval.episodes.size());
  std::fputs(format_eval_table(summarise_evaluation(r.eval, r.fleet_size)).c_str(), stdout);
}

}  // namespace

int run_train(const Args& args) {
  Registry& registry = registry_for(args);
  const config::Schema schema = run_schema(registry);
  const ParsedCommandLine parsed = parse_command_line(schema, "train", args, kTrainOptions);
  if (parsed.help) {
    std::fputs(help_text(schema, "train", {}, kTrainOptions).c_str(), stdout);
    return kExitOk;
  }
  const config::RunSettings run = config::run_settings_from(parsed.config);
  const std::optional<std::string> resume = parsed.value("resume");
  if (resume) check_resume_options(parsed);

  InterruptWatch interrupt;
  ProgressReporter progress(stderr, run.log_every_s, run.quiet);
  TrainJob job;
  job.registry = &registry;
  job.config = &parsed.config;
  job.command_line = parsed.command_line;
  job.threads = resolve_thread_count(run.threads);
  job.stop = interrupt.flag();
  job.progress = &progress;
  TrainJobResult result;
  job.existing =
      parsed.has_switch("overwrite") ? h5::ExistingFile::kReplace : h5::ExistingFile::kRefuse;
  if (resume) {
    job.out_path = result_path_of(*resume);
    result = resume_train_job(job, schema);
  } else {
    const TrainSettings train = train_settings_from(parsed.config);
    job.out_path = config::output_path(parsed.config, registry.algorithm(train.algorithm).name);
    result = run_train_job(job);
  }
  switch (result.end) {
    case JobEnd::kInterrupted:
      std::fprintf(stderr, "uavmarl: %s\n", result.message.c_str());
      return kExitInterrupted;
    case JobEnd::kFailed:
      std::fprintf(stderr, "uavmarl: %s\n", result.message.c_str());
      return kExitRunFailed;
    case JobEnd::kDone:
      break;
  }
  if (result.resumed_at_iteration >= 0) {
    std::printf("resumed at iteration %lld\n", static_cast<long long>(result.resumed_at_iteration));
  }
  print_result(result);
  std::printf("results: %s\n", job.out_path.c_str());
  return kExitOk;
}

}  // namespace uavmarl::cli
