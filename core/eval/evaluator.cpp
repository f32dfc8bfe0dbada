#include "core/eval/evaluator.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <mutex>

namespace uavmarl {
namespace {

// What one thread needs to play episodes: sized once, reused for every episode.
struct Worker {
  Worker(const EnvConfig& config, std::shared_ptr<const Scenario> scenario,
         const PolicyFactory& make_policy, bool stochastic)
      : env(config, scenario),
        bound(config),
        observations(static_cast<size_t>(config.fleet_size) * env.observation_size()),
        actions(config.fleet_size),
        rewards(config.fleet_size) {
    policy = make_policy(PolicyContext{config, *scenario, stochastic});
  }
  Env env;
  MissionBoundTracker bound;
  std::unique_ptr<Policy> policy;
  std::vector<float> observations;
  std::vector<int8_t> actions;
  std::vector<float> rewards;
};

void play_episode(Worker& w, uint64_t seed, Trajectory* trajectory) {
  w.env.reset(seed);
  w.env.set_record_tasks(trajectory != nullptr);
  w.policy->begin_episode(w.env, seed);
  if (trajectory) trajectory->begin(w.env);
  w.bound.begin(w.env);
  StepResult end;
  while (!w.env.done()) {
    w.env.write_observations(w.observations);
    w.policy->act(w.env, w.observations, w.actions);
    if (trajectory) trajectory->record_decision(w.env, w.observations, w.actions);
    end = w.env.step(w.actions, w.rewards);
    w.bound.observe(w.env);
    if (trajectory) trajectory->record_outcome(w.env, w.rewards);
  }
  if (trajectory) trajectory->record_end(w.env, end);
}

}  // namespace

EvaluationResult evaluate(const EnvConfig& config, std::shared_ptr<const Scenario> scenario,
                          const PolicyFactory& make_policy, const EvaluationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  EvaluationResult result;
  result.episodes.resize(options.episodes);
  result.bounds.resize(options.episodes);
  const int recorded = std::min(options.record, options.episodes);
  result.trajectories.resize(recorded);
  std::vector<uint8_t> finished(options.episodes, 0);

  tbb::enumerable_thread_specific<std::unique_ptr<Worker>> workers;
  std::mutex progress_mutex;
  int done = 0;
  tbb::parallel_for(0, options.episodes, [&](int e) {
    if (options.stop && options.stop->load(std::memory_order_relaxed)) return;
    auto& worker = workers.local();
    if (!worker)
      worker = std::make_unique<Worker>(config, scenario, make_policy, options.stochastic);
    Trajectory* trajectory = e < recorded ? &result.trajectories[e] : nullptr;
    if (trajectory) trajectory->episode = e;
    play_episode(*worker, evaluation_episode_seed(options.seed, static_cast<uint64_t>(e)),
                 trajectory);
    result.episodes[e] = worker->env.metrics();
    result.bounds[e] = worker->bound.bound();
    finished[e] = 1;
    if (options.on_progress) {
      std::lock_guard lock(progress_mutex);
      options.on_progress(++done, options.episodes);
    }
  });
  // Keep only a complete prefix, so an interrupted evaluation still reads as episodes 0..k.
  size_t complete = 0;
  while (complete < finished.size() && finished[complete]) ++complete;
  if (complete < finished.size()) {
    result.interrupted = true;
    result.episodes.resize(complete);
    result.bounds.resize(complete);
    if (result.trajectories.size() > complete) result.trajectories.resize(complete);
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace uavmarl
