#include "core/run/eval_job.h"

#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/exec/threads.h"
#include "core/nn/precision.h"
#include "core/results/eval_writer.h"
#include "core/results/run_metadata.h"
#include "core/results/scenario_writer.h"
#include "core/train/checkpoint_policy.h"

namespace uavmarl {

EvaluationOptions evaluation_options(const config::Config& config, const std::string& policy,
                                     const std::atomic<bool>* stop, ProgressReporter* progress) {
  const config::EvalSettings settings = config::eval_settings_from(config);
  EvaluationOptions options;
  options.episodes = static_cast<int>(settings.episodes);
  options.record = static_cast<int>(settings.record_episodes);
  options.seed = static_cast<uint64_t>(config::run_settings_from(config).seed);
  options.stochastic = settings.stochastic;
  options.stop = stop;
  if (progress) {
    options.on_progress = [progress, policy](int done, int total) {
      progress->report("eval " + policy + ": " + std::to_string(done) + "/" +
                           std::to_string(total) + " episodes",
                       false);
    };
  }
  return options;
}

EvalJobResult run_eval_job(const EvalJob& job) {
  const config::Config& config = *job.config;
  const EnvConfig env = env_config_from(config);
  const config::RunSettings run = config::run_settings_from(config);
  const config::EvalSettings settings = config::eval_settings_from(config);
  const auto scenario = Scenario::load(env);
  EvalJobResult result;
  result.fleet_size = env.fleet_size;
  result.scenario_origin = scenario->origin();
  PolicyFactory make_policy;
  if (!job.checkpoint.empty()) {
    const std::string precision =
        config.schema().contains("nn.precision") ? config.get_text("nn.precision") : "";
    auto trained = std::make_shared<const LoadedCheckpoint>(
        load_checkpoint(job.checkpoint, *job.registry, config.schema(), env, scenario, precision));
    result.policy = trained->algorithm;
    make_policy = checkpoint_policy_factory(std::move(trained));
  } else {
    const PolicyEntry& policy = job.registry->policy(settings.policy);
    result.policy = policy.name;
    make_policy = policy.make;
  }
  result.out_path = job.out_path.empty()
                        ? std::filesystem::path(config::output_path(config, result.policy))
                        : job.out_path;
  // Claim the output first: a refused or unwritable path fails before any work.
  h5::AtomicOutputFile out(result.out_path, job.existing);

  const EvaluationOptions options =
      evaluation_options(config, result.policy, job.stop, job.progress);
  result.eval = run_in_arena(job.arena, job.threads,
                             [&] { return evaluate(env, scenario, make_policy, options); });
  if (job.progress) job.progress->finish();
  if (result.eval.interrupted) {
    result.end = JobEnd::kInterrupted;
    return result;  // OUT removes its partial file
  }
  write_run_metadata(out.file(), {job.command_line, config.to_ini(), result.policy,
                                  static_cast<uint64_t>(run.seed), job.threads,
                                  nn::precision_name(nn::precision_from(config))});
  write_scenario(out.file(), *scenario);
  write_eval(out.file(), result.eval,
             {result.policy, job.checkpoint, settings.stochastic, env.fleet_size});
  out.commit();
  return result;
}

}  // namespace uavmarl
