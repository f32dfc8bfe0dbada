// `uavmarl train --algo NAME`: trains one algorithm on one configuration; writes the
// learning curve, the final checkpoint and a final evaluation to one HDF5 file.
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
#include "core/exec/threads.h"
#include "core/io/atomic_file.h"
#include "core/results/eval_writer.h"
#include "core/results/run_metadata.h"
#include "core/results/scenario_writer.h"
#include "core/train/trainer.h"

namespace uavmarl::cli {
namespace {

const CommandOptions kTrainOptions{.switches = {overwrite_switch()}, .values = {}};

}  // namespace

int run_train(const Args& args) {
  Registry& registry = registry_for(args);
  const config::Schema schema = run_schema(registry);
  const ParsedCommandLine parsed = parse_command_line(schema, "train", args, kTrainOptions);
  if (parsed.help) {
    std::fputs(help_text(schema, "train", {}, kTrainOptions).c_str(), stdout);
    return kExitOk;
  }
  const EnvConfig env = env_config_from(parsed.config);
  const config::RunSettings run = config::run_settings_from(parsed.config);
  const config::EvalSettings eval = config::eval_settings_from(parsed.config);
  const TrainSettings train = train_settings_from(parsed.config);
  const AlgorithmEntry& entry = registry.algorithm(train.algorithm);
  const auto scenario = Scenario::load(env);
  const std::string out_path = config::output_path(parsed.config, entry.name);
  h5::AtomicOutputFile out(out_path, parsed.has_switch("overwrite") ? h5::ExistingFile::kReplace
                                                                    : h5::ExistingFile::kRefuse);
  const int threads = resolve_thread_count(run.threads);
  const auto seed = static_cast<uint64_t>(run.seed);
  write_run_metadata(out.file(),
                     {parsed.command_line, parsed.config.to_ini(), entry.name, seed, threads});
  write_scenario(out.file(), *scenario);

  InterruptWatch interrupt;
  ProgressReporter progress(stderr, run.log_every_s, run.quiet);
  auto algorithm = entry.make(TrainContext{parsed.config, env, scenario, seed});
  const TrainLoopResult trained = run_with_threads(threads, [&] {
    return run_training(
        *algorithm, out.file(),
        {entry.name, train.budget_steps, train.count_steps_by, interrupt.flag(), &progress});
  });
  progress.finish();
  write_checkpoint(out.file(), *algorithm, trained);
  if (trained.interrupted) {
    out.keep_partial();
    std::fprintf(stderr,
                 "uavmarl: interrupted after %lld iterations; checkpoint and curve kept in %s\n",
                 static_cast<long long>(trained.iterations), out.partial_path().c_str());
    return kExitInterrupted;
  }

  EvaluationOptions options;
  options.episodes = static_cast<int>(eval.episodes);
  options.record = static_cast<int>(eval.record_episodes);
  options.seed = seed;
  options.stochastic = eval.stochastic;
  options.stop = interrupt.flag();
  const PolicyFactory make_policy = [&](const PolicyContext& context) {
    return algorithm->make_policy(context.stochastic);
  };
  const EvaluationResult result =
      run_with_threads(threads, [&] { return evaluate(env, scenario, make_policy, options); });
  if (result.interrupted) {
    out.keep_partial();
    std::fprintf(stderr, "uavmarl: interrupted during the final evaluation; training kept in %s\n",
                 out.partial_path().c_str());
    return kExitInterrupted;
  }
  write_eval(out.file(), result, {entry.name, out_path, eval.stochastic, env.fleet_size});
  out.commit();

  std::printf("%s: %lld iterations, %lld env steps, %lld agent steps in %.1f s; N = %d UAVs\n",
              entry.name.c_str(), static_cast<long long>(trained.iterations),
              static_cast<long long>(trained.env_steps),
              static_cast<long long>(trained.agent_steps), trained.wall_s, env.fleet_size);
  std::printf("final evaluation, %d episodes (%s):\n", options.episodes,
              eval.stochastic ? "sampled actions" : "most likely actions");
  std::fputs(format_eval_table(summarise_episodes(result.episodes, env.fleet_size)).c_str(),
             stdout);
  std::printf("results: %s\n", out_path.c_str());
  return kExitOk;
}

}  // namespace uavmarl::cli
