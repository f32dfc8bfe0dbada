#include "core/run/train_job.h"

#include <optional>
#include <system_error>

#include "core/config/ini_source.h"
#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/error.h"
#include "core/exec/threads.h"
#include "core/io/attribute.h"
#include "core/io/group.h"
#include "core/io/table_io.h"
#include "core/nn/precision.h"
#include "core/results/eval_writer.h"
#include "core/results/scenario_writer.h"
#include "core/run/eval_job.h"
#include "core/train/checkpoint_file.h"

namespace uavmarl {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

bool file_exists(const fs::path& path) {
  std::error_code error;
  return fs::exists(path, error);
}

// What a run reads from its configuration, resolved once.
struct RunPlan {
  const TrainJob& job;
  const config::Config& config;
  const AlgorithmEntry& entry;
  EnvConfig env;
  std::shared_ptr<const Scenario> scenario;
  TrainSettings train;
  config::EvalSettings eval;
  uint64_t seed;
  RunMetadata metadata;

  RunPlan(const TrainJob& job, const config::Config& config, const AlgorithmEntry& entry,
          std::string command_line)
      : job(job),
        config(config),
        entry(entry),
        env(env_config_from(config)),
        scenario(Scenario::load(env)),
        train(train_settings_from(config)),
        eval(config::eval_settings_from(config)),
        seed(static_cast<uint64_t>(config::run_settings_from(config).seed)),
        metadata{std::move(command_line),
                 config.to_ini(),
                 entry.name,
                 seed,
                 job.threads,
                 nn::precision_name(nn::precision_from(config))} {}

  std::unique_ptr<Algorithm> make_algorithm() const {
    return entry.make(TrainContext{config, env, scenario, seed, resolve_thread_count(job.threads)});
  }
};

EvaluationResult final_evaluation(const RunPlan& plan, const Algorithm& algorithm) {
  const EvaluationOptions options =
      evaluation_options(plan.config, plan.entry.name, plan.job.stop, plan.job.progress);
  const PolicyFactory make_policy = [&](const PolicyContext& context) {
    return algorithm.make_policy(context.stochastic);
  };
  return run_in_arena(plan.job.arena, plan.job.threads,
                      [&] { return evaluate(plan.env, plan.scenario, make_policy, options); });
}

// Trains from PROGRESS to the budget, then evaluates; OUT is the live file with its
// metadata and scenario written, RESTORED_ROWS the curve a resumed run starts from.
TrainJobResult run_session(const RunPlan& plan, h5::AtomicOutputFile& out, Algorithm& algorithm,
                           TrainProgress& progress, const h5::Table* restored_rows) {
  TrainJobResult result;
  result.algorithm = plan.entry.name;
  result.fleet_size = plan.env.fleet_size;
  // Closed before OUT is: a dataset must not outlive its file.
  std::optional<TrainCurve> curve;
  curve.emplace(out.file(), algorithm.scalar_names());
  if (restored_rows) curve->restore(*restored_rows);
  const fs::path checkpoint_path = checkpoint_path_for(out.final_path());
  const auto checkpoint = [&] {
    save_checkpoint_file(checkpoint_path, plan.metadata, *curve, algorithm, progress);
  };
  // A new run checkpoints before its first iteration, so that a failure at any point
  // leaves a good checkpoint behind.
  if (!restored_rows) checkpoint();

  TrainLoopOptions options;
  options.algorithm = plan.entry.name;
  options.budget_steps = plan.train.budget_steps;
  options.count_steps_by = plan.train.count_steps_by;
  options.stop = plan.job.stop;
  options.progress = plan.job.progress;
  options.after_iteration = [&](const TrainProgress& p) {
    if (p.iterations % plan.train.checkpoint_every == 0) checkpoint();
  };
  const TrainLoopResult loop = run_in_arena(plan.job.arena, plan.job.threads, [&] {
    return run_training(algorithm, *curve, progress, options);
  });
  if (plan.job.progress) plan.job.progress->finish();
  result.progress = progress;
  const std::string resume_hint =
      "; continue with: uavmarl train --resume " + out.final_path().string();

  if (loop.end == TrainLoopEnd::kNonFinite) {
    curve.reset();
    const int64_t good = checkpoint_iteration(out.final_path());
    out.keep_partial();
    result.end = JobEnd::kFailed;
    result.message = "training stopped: non-finite " + loop.message +
                     "; the last good checkpoint, iteration " + std::to_string(good) +
                     ", is kept in " + quoted(checkpoint_path) + " and the curve in " +
                     quoted(out.partial_path()) +
                     "; resuming would repeat the same computation: start again with a lower "
                     "learning rate or gradient clipping (--overwrite)";
    return result;
  }
  checkpoint();
  curve.reset();
  write_checkpoint_group(h5::create_group(out.file(), "train/checkpoint"), algorithm, progress);
  if (loop.end == TrainLoopEnd::kInterrupted) {
    out.keep_partial();
    result.end = JobEnd::kInterrupted;
    result.message = "interrupted after iteration " + std::to_string(progress.iterations) +
                     "; checkpoint in " + quoted(checkpoint_path) + resume_hint;
    return result;
  }
  result.eval = final_evaluation(plan, algorithm);
  if (plan.job.progress) plan.job.progress->finish();
  if (result.eval.interrupted) {
    out.keep_partial();
    result.end = JobEnd::kInterrupted;
    result.message = "interrupted during the final evaluation; training is complete and kept in " +
                     quoted(checkpoint_path) + resume_hint;
    return result;
  }
  write_eval(
      out.file(), result.eval,
      {plan.entry.name, out.final_path().string(), plan.eval.stochastic, plan.env.fleet_size});
  out.commit();
  std::error_code ignored;
  fs::remove(checkpoint_path, ignored);  // the result file holds the final checkpoint
  return result;
}

void refuse_interrupted_run(const fs::path& result_path) {
  const fs::path checkpoint = checkpoint_path_for(result_path);
  const fs::path partial = h5::partial_path_for(result_path);
  if (!file_exists(checkpoint) && !file_exists(partial)) return;
  // A finished result beside them: leftovers of a kill between its rename and the clean-up;
  // the output check that follows refuses the existing result.
  if (file_exists(result_path)) return;
  const int64_t iteration = checkpoint_iteration(result_path);
  const std::string what = iteration >= 0
                               ? quoted(checkpoint) + " holds an interrupted run (iteration " +
                                     std::to_string(iteration) +
                                     "): continue it with `uavmarl train "
                                     "--resume " +
                                     result_path.string() + "`, or"
                               : quoted(partial) + " is left from an interrupted run;";
  throw UsageError(what + " pass --overwrite to start again");
}

// A result file is there: a finished run, unless it cannot be read (cut short by a full
// disk or a copy, say), which is not "finished" but damaged.
[[noreturn]] void refuse_finished_run(const fs::path& result_path) {
  try {
    const h5::File file = h5::File::open_read_only(result_path);
    h5::read_string_attr(file, "config");
    h5::table_rows(file, "train/curve");
  } catch (const std::exception& e) {
    throw UsageError("--resume: " + quoted(result_path) + " is damaged (" + e.what() +
                     "); it cannot be resumed: remove it, or train again with --overwrite");
  }
  throw UsageError("--resume: " + quoted(result_path) +
                   " is a finished run (trained and evaluated); there is nothing to resume");
}

}  // namespace

fs::path result_path_of(const fs::path& any_run_file) {
  std::string name = any_run_file.string();
  for (const std::string suffix : {".partial", ".ckpt"}) {
    if (name.ends_with(suffix)) name.resize(name.size() - suffix.size());
  }
  return name;
}

int64_t checkpoint_iteration(const fs::path& result_path) {
  const fs::path path = checkpoint_path_for(result_path);
  if (!file_exists(path)) return -1;
  try {
    const h5::File file = h5::File::open_read_only(path);
    return h5::read_int_attr(h5::open_group(file, "train/checkpoint/loop"), "iteration");
  } catch (const std::exception&) {
    return -1;
  }
}

TrainJobResult run_train_job(const TrainJob& job) {
  const AlgorithmEntry& entry = job.registry->algorithm(train_settings_from(*job.config).algorithm);
  if (job.existing == h5::ExistingFile::kRefuse) refuse_interrupted_run(job.out_path);
  const RunPlan plan(job, *job.config, entry, job.command_line);
  auto algorithm = plan.make_algorithm();
  h5::AtomicOutputFile out(job.out_path, job.existing);
  std::error_code ignored;
  fs::remove(checkpoint_path_for(job.out_path), ignored);  // --overwrite: a stale one
  write_run_metadata(out.file(), plan.metadata);
  write_scenario(out.file(), *plan.scenario);
  TrainProgress progress;
  return run_session(plan, out, *algorithm, progress, nullptr);
}

TrainJobResult resume_train_job(const TrainJob& job, const config::Schema& schema) {
  const fs::path& result_path = job.out_path;
  if (file_exists(result_path) && job.existing == h5::ExistingFile::kRefuse) {
    refuse_finished_run(result_path);
  }
  const fs::path checkpoint_path = checkpoint_path_for(result_path);
  if (!file_exists(checkpoint_path)) {
    throw UsageError("--resume: no checkpoint " + quoted(checkpoint_path) + " for " +
                     quoted(result_path) + "; pass the result file of an interrupted train");
  }
  config::Config stored(schema);
  std::string algorithm_name, command_line;
  h5::Table rows;
  TrainProgress progress;
  std::unique_ptr<Algorithm> algorithm;
  std::optional<RunPlan> plan;
  try {
    const h5::File file = h5::File::open_read_only(checkpoint_path);
    config::apply_ini_text(stored, h5::read_string_attr(file, "config"),
                           checkpoint_path.string() + ":config");
    algorithm_name = h5::read_string_attr(file, "algorithm");
    command_line = h5::read_string_attr(file, "command_line");
    plan.emplace(job, stored, job.registry->algorithm(algorithm_name), command_line);
    algorithm = plan->make_algorithm();
    read_checkpoint_group(h5::open_group(file, "train/checkpoint"), *algorithm, progress);
    rows = h5::read_table(file, "train/curve");
  } catch (const RunError& e) {
    throw UsageError("--resume: " + quoted(checkpoint_path) + " is damaged: " + e.what());
  }
  if (rows.num_rows() != static_cast<size_t>(progress.iterations)) {
    throw UsageError("--resume: " + quoted(checkpoint_path) + " is damaged: its curve has " +
                     std::to_string(rows.num_rows()) + " rows for " +
                     std::to_string(progress.iterations) + " iterations");
  }
  h5::AtomicOutputFile out(result_path, job.existing);
  write_run_metadata(out.file(), plan->metadata);
  h5::write_string_attr(out.file(), "resumed_by", job.command_line);
  h5::write_int_attr(out.file(), "resumed_at_iteration", progress.iterations);
  write_scenario(out.file(), *plan->scenario);
  TrainJobResult result = run_session(*plan, out, *algorithm, progress, &rows);
  result.resumed_at_iteration = static_cast<int64_t>(rows.num_rows());
  return result;
}

}  // namespace uavmarl
