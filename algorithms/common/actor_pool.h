// The actors of an asynchronous actor-learner algorithm and how they meet the learner
// (algorithms/README.md, "Asynchrony"). train.workers logical actors (FragmentActor)
// fill rollout fragments from a fixed pool of buffers; the learner takes a batch of them.
//
// Asynchronous (train.deterministic = false and a thread budget of at least 2): beside the
// learner's thread the pool starts budget - 1 actor threads (at most one per actor), so
// the budget bounds them all. The budget is TrainContext::threads (`train`: --threads; a
// sweep's cell: its share of the sweep's threads), else the calling arena's concurrency;
// actor thread p runs actors p, p + threads, ... in turn,
// stepping their environments on its own one-thread TBB arena. An actor takes the newest
// published weights, samples a fragment and pushes it into the bounded learner queue,
// waiting there while it is full; the learner pops fragments as they come.
//
// Lock-step (train.deterministic = true, or a budget of one thread): the learner's call
// samples the batch itself, on the TBB pool, before it trains: fragment i of the run comes
// from actor i mod workers, with the weights published last, so a seeded run repeats
// bit for bit whatever the thread count.
//
// The buffers (queue capacity + threads + one batch) are allocated once; a fragment moves
// between the free list, an actor, the queue and the learner, never copied, so an actor
// never waits for a free buffer, only on the full queue. After the last update the actors
// fill the queue and wait there, idle, until stop() or the destructor.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "algorithms/common/fragment_actor.h"
#include "algorithms/common/rollout_fragment.h"
#include "algorithms/common/weight_broadcast.h"
#include "core/algorithm.h"
#include "core/exec/bounded_queue.h"
#include "core/io/location.h"

namespace uavmarl {

struct ActorPoolSettings {
  int actors = 8;          // train.workers
  int envs_per_actor = 2;  // train.envs_per_worker
  int fragment_steps = 50;
  int queue_capacity = 16;  // fragments
  int batch_fragments = 1;  // fragments per learner batch
  bool deterministic = false;
};

// The actor threads a pool of ACTORS starts with a budget of THREADS (the learner's
// included): none when DETERMINISTIC or THREADS < 2, else THREADS - 1, at most ACTORS.
int actor_thread_count(int actors, int threads, bool deterministic);
// The same for a run of CONFIG (train.workers, train.deterministic): the
// AlgorithmEntry::extra_threads of the algorithms built on this pool.
int actor_thread_count(const config::Config& config, int threads);

class ActorPool {
 public:
  using Clock = std::chrono::steady_clock;

  ActorPool(const TrainContext& context, const ActorPoolSettings& settings,
            const nn::MlpSpec& actor_spec, const WeightBroadcast& weights, uint64_t seed);
  ~ActorPool();  // stops the threads, even ones waiting on a full queue
  ActorPool(const ActorPool&) = delete;
  ActorPool& operator=(const ActorPool&) = delete;

  // The next batch_fragments fragments into BATCH, and the time the caller waited for
  // them. Lock-step: fragments FIRST .. FIRST + batch_fragments - 1 of the schedule.
  // The first call picks the mode from the thread budget (TrainContext::threads, or the
  // calling arena's concurrency when that is 0).
  void next_batch(int64_t first, std::vector<RolloutFragment*>& batch, Clock::duration& waited);
  // Gives BATCH's buffers back once the learner is done with them.
  void release(std::vector<RolloutFragment*>& batch);

  bool asynchronous() const { return actor_threads_ > 0; }
  int actor_threads() const { return actor_threads_; }
  int actors() const { return static_cast<int>(actors_.size()); }
  // Time actor threads spent waiting on a full queue since the last call, summed.
  Clock::duration take_blocked_time();

  // Every actor's environments and RNG into/from GROUP/actor_<k>. With threads running,
  // they are paused at fragment boundaries first: the saved environments then follow
  // the fragments already sampled, including those still queued, which a resumed run
  // does not get back; only the lock-step mode resumes bit for bit.
  void save(h5::Location group);
  void load(h5::Location group);

  // Stops and joins the threads; idempotent.
  void stop();

 private:
  void start(int actor_threads);
  void sample_lock_step(int64_t first, std::vector<RolloutFragment*>& batch);
  void run_thread(int thread);
  void pause();
  void resume();
  void fail(std::exception_ptr error);

  ActorPoolSettings settings_;
  const WeightBroadcast& weights_;
  std::vector<std::unique_ptr<FragmentActor>> actors_;
  std::vector<std::unique_ptr<RolloutFragment>> buffers_;
  int fragment_envs_ = 0, fleet_ = 0, obs_size_ = 0, max_episode_steps_ = 0;
  int thread_budget_ = 0;  // TrainContext::threads
  bool started_ = false;

  // Asynchronous mode.
  std::unique_ptr<BoundedQueue<RolloutFragment*>> free_, full_;
  int actor_threads_ = 0;  // fixed before the threads start, cleared once they are joined
  std::vector<std::thread> threads_;
  std::atomic<int64_t> blocked_ns_{0};
  std::mutex state_mutex_;
  std::condition_variable state_changed_;
  bool paused_ = false, stopping_ = false;
  int sampling_ = 0;  // threads inside FragmentActor::sample
  std::exception_ptr error_;
};

}  // namespace uavmarl
