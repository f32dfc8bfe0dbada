// `uavmarl sweep`: the product of axes (algorithms x fleet sizes x arrival rates x seeds x
// any other key) as cells, one result file each, run in-process and in parallel, skipped
// when done, resumed when interrupted, shardable across machines (core/sweep/).
#include <chrono>
#include <cstdio>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/registry_setup.h"
#include "core/config/run_keys.h"
#include "core/error.h"
#include "core/exec/interrupt.h"
#include "core/exec/progress.h"
#include "core/exec/threads.h"
#include "core/sweep/cell_status.h"
#include "core/sweep/shard.h"
#include "core/sweep/sweep_keys.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_spec.h"
#include "core/sweep/sweep_summary.h"

namespace uavmarl::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const CommandOptions kSweepOptions{
    .switches = {{"overwrite",
                  "redo every cell (of this shard), done or not, and accept a folder "
                  "of another sweep configuration"},
                 {"list", "print the cells (index, status, file, key) and run nothing"},
                 {"summarise", "rebuild sweep.h5 from the cell files and run nothing"}},
    .values = {{"axis", "KEY=V1,V2",
                "sweep another key over these values ('|' between values that hold commas)", true},
               {"shard", "I/N", "run only the cells whose index % N == I (Slurm job arrays)"}}};

constexpr const char* kSweepHelp =
    "Runs every combination of the axes as one cell each: --algo A1,A2 (registered\n"
    "algorithms: train then evaluate; heuristic policies: evaluate), --fleet N1,N2,\n"
    "--arrival-rate R1,R2, --seeds 0-4 (or 0,1,2), --axis KEY=V1,V2 (repeatable), or the\n"
    "same lists in a [sweep] section of a --config file. Every other key sets the base\n"
    "configuration of every cell. Cells are numbered 0..C-1 with the last axis fastest:\n"
    "algorithm, fleet, arrival rate, extra axes in order, seed. Cell files go to\n"
    "results/<run.experiment>/ (or the folder --out names) as\n"
    "<algorithm>-n<fleet>-l<arrival>-s<seed>[_<key>-<value>...].h5, with sweep.h5, one row\n"
    "per cell, rebuilt at the end. Done cells are skipped, interrupted learning cells\n"
    "resume from their checkpoints: rerun the same command after an interruption.\n\n";

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

fs::path sweep_folder(const config::RunSettings& run) {
  return run.out.empty() ? fs::path("results") / run.experiment : fs::path(run.out);
}

void print_list(const std::vector<const sweep::SweepCell*>& cells,
                const std::vector<sweep::CellStatus>& statuses, size_t total,
                const sweep::Shard& shard, const fs::path& folder) {
  std::printf("%zu cells in %s", total, quoted(folder).c_str());
  if (shard.count > 1) std::printf(", %zu in shard %s", cells.size(), shard.text().c_str());
  std::printf("\n%5s  %-26s  %-36s  %s\n", "index", "status", "file", "key");
  for (size_t i = 0; i < cells.size(); ++i) {
    std::printf("%5zu  %-26s  %-36s  %s\n", cells[i]->index, describe(statuses[i]).c_str(),
                cells[i]->path.filename().c_str(), cells[i]->key.c_str());
  }
}

struct Timing {
  double wall_s = 0.0;
  double cpu_s = 0.0;   // the process's CPU time while the cells ran
  double run_s = 0.0;   // the cells' job calls
  double work_s = 0.0;  // their episodes and training
  int threads = 0;      // --threads
};

void print_report(const sweep::SweepRunResult& result,
                  const std::vector<const sweep::SweepCell*>& cells, const Timing& timing) {
  for (size_t i = 0; i < cells.size(); ++i) {
    const sweep::CellOutcome& outcome = result.outcomes[i];
    // A batch job's log must show that a requeued task continued rather than restarted.
    if (outcome.resumed_at >= 0) {
      std::printf("cell %zu (%s) resumed from its checkpoint at iteration %lld\n", cells[i]->index,
                  cells[i]->key.c_str(), static_cast<long long>(outcome.resumed_at));
    }
    if (outcome.end == sweep::CellEnd::kFailed) {
      std::fprintf(stderr, "uavmarl: cell %zu (%s) failed: %s\n", cells[i]->index,
                   cells[i]->key.c_str(), outcome.message.c_str());
    }
  }
  std::printf(
      "cells: %d run, %d skipped (done before), %d failed, %d interrupted, %d not started\n",
      result.count(sweep::CellEnd::kDone), result.count(sweep::CellEnd::kSkipped),
      result.count(sweep::CellEnd::kFailed), result.count(sweep::CellEnd::kInterrupted),
      result.count(sweep::CellEnd::kNotStarted));
  // The overhead is the share of the threads' time the sweep left idle: wall time against
  // the CPU time it used divided by its threads (a busy sweep keeps every thread at work
  // until its end). TBB threads that spin while waiting for work count as busy, so this
  // errs low by their spin. The cells' own run times, summed, no longer give the ideal
  // once cells share threads (a cell helped by idle threads ends sooner, its run time counting
  // one thread), so they are printed for reference only.
  const double busy_s = timing.cpu_s / timing.threads;
  std::printf(
      "timing: wall %.2f s on %d threads (%d cells at once, %d thread%s each, arena of %d); CPU "
      "time %.2f s / %d threads = %.2f s; overhead %.1f%%; cells' own run time %.2f s in all "
      "(episodes and training %.2f s)\n",
      timing.wall_s, timing.threads, result.plan.concurrent_cells, result.plan.cell_threads,
      result.plan.cell_threads == 1 ? "" : "s", result.plan.arena_threads, timing.cpu_s,
      timing.threads, busy_s, busy_s > 0 ? 100.0 * (timing.wall_s / busy_s - 1.0) : 0.0,
      timing.run_s, timing.work_s);
}

}  // namespace

int run_sweep(const Args& args) {
  const auto start = Clock::now();
  Registry& registry = registry_for(args);
  const config::Schema schema = sweep::sweep_command_schema(run_schema(registry));
  const ParsedCommandLine parsed = parse_command_line(schema, "sweep", args, kSweepOptions);
  if (parsed.help) {
    std::fputs(kSweepHelp, stdout);
    std::fputs(help_text(schema, "sweep", {}, kSweepOptions).c_str(), stdout);
    return kExitOk;
  }
  const config::RunSettings run = config::run_settings_from(parsed.config);
  const sweep::Shard shard = sweep::parse_shard(parsed.value("shard").value_or("0/1"));
  const auto axis_options =
      parsed.values.count("axis") ? parsed.values.at("axis") : std::vector<std::string>{};
  const sweep::SweepSpec spec = sweep::sweep_spec_from(parsed.config, axis_options, registry);
  config::Config base = parsed.config;
  sweep::store_canonical(base, spec);
  const fs::path folder = sweep_folder(run);
  const std::vector<sweep::SweepCell> all = sweep::enumerate_cells(base, spec, folder);
  const bool overwrite = parsed.has_switch("overwrite");

  // Every check comes before anything is written.
  if (!overwrite) sweep::check_manifest(folder, base);
  std::vector<const sweep::SweepCell*> cells;
  std::vector<sweep::CellStatus> statuses;
  for (const sweep::SweepCell& cell : all) {
    if (!shard.contains(cell.index)) continue;
    cells.push_back(&cell);
    statuses.push_back(overwrite ? sweep::CellStatus{} : sweep::read_cell_status(cell));
  }
  if (parsed.has_switch("list")) {
    print_list(cells, statuses, all.size(), shard, folder);
    return kExitOk;
  }
  const int threads = resolve_thread_count(run.threads);
  const RunMetadata metadata{
      parsed.command_line, base.to_ini(), "sweep", static_cast<uint64_t>(run.seed), threads,
      /*nn_precision=*/""};  // each cell's file records its own
  const auto summarise = [&] {
    sweep::write_summary(folder, sweep::summary_table(all, spec), metadata);
  };
  if (parsed.has_switch("summarise")) {
    summarise();
    std::printf("summary of %zu cells: %s\n", all.size(),
                quoted(sweep::summary_path(folder)).c_str());
    return kExitOk;
  }
  // The manifest first, so that a sweep killed before its end still records its axes.
  summarise();

  InterruptWatch interrupt;
  ProgressReporter progress(stderr, run.log_every_s, run.quiet);
  sweep::SweepRunOptions options;
  options.registry = &registry;
  options.schema = &schema;
  options.command_line = parsed.command_line;
  options.threads = threads;
  options.overwrite = overwrite;
  options.stop = interrupt.flag();
  options.progress = &progress;
  const sweep::SweepRunResult result = sweep::run_cells(cells, statuses, options);
  summarise();

  Timing timing;
  timing.threads = threads;
  timing.cpu_s = result.cpu_s;
  for (const sweep::CellOutcome& outcome : result.outcomes) {
    timing.run_s += outcome.run_s;
    timing.work_s += outcome.work_s;
  }
  timing.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  print_report(result, cells, timing);
  std::printf("summary: %s\n", quoted(sweep::summary_path(folder)).c_str());
  if (interrupt.requested()) {
    if (overwrite) {
      // --overwrite redoes every cell on each run, so "the same command" would start over.
      std::fprintf(stderr,
                   "uavmarl: sweep interrupted; the cells it finished are kept: rerun without "
                   "--overwrite to continue (cells still holding the earlier configuration are "
                   "then refused by name; --overwrite again redoes every cell)\n");
    } else {
      std::fprintf(stderr,
                   "uavmarl: sweep interrupted; finished cells are kept and learning cells keep "
                   "their checkpoints: rerun the same command to continue\n");
    }
    return kExitInterrupted;
  }
  return result.count(sweep::CellEnd::kFailed) > 0 ? kExitRunFailed : kExitOk;
}

}  // namespace uavmarl::cli
