#include "algorithms/common/actor_pool.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <string>

#include "core/error.h"
#include "core/io/group.h"
#include "core/train/train_keys.h"

namespace uavmarl {
namespace {

constexpr uint64_t kEnvStream = 11, kActionStream = 12;

std::string actor_group(int k) { return "actor_" + std::to_string(k); }

}  // namespace

int actor_thread_count(int actors, int threads, bool deterministic) {
  if (deterministic) return 0;
  return std::max(0, std::min(actors, threads - 1));
}

int actor_thread_count(const config::Config& config, int threads) {
  const TrainSettings train = train_settings_from(config);
  return actor_thread_count(train.workers, threads, train.deterministic);
}

ActorPool::ActorPool(const TrainContext& context, const ActorPoolSettings& settings,
                     const nn::MlpSpec& actor_spec, const WeightBroadcast& weights, uint64_t seed)
    : settings_(settings),
      weights_(weights),
      fragment_envs_(settings.envs_per_actor),
      fleet_(context.env.fleet_size),
      obs_size_(Env::observation_size(context.env)),
      max_episode_steps_(context.env.max_steps),
      thread_budget_(context.threads) {
  actors_.reserve(settings.actors);
  for (int k = 0; k < settings.actors; ++k) {
    actors_.push_back(std::make_unique<FragmentActor>(context, k, settings.envs_per_actor,
                                                      actor_spec, derive_seed(seed, kEnvStream, k),
                                                      derive_seed(seed, kActionStream, k)));
  }
}

ActorPool::~ActorPool() { stop(); }

void ActorPool::next_batch(int64_t first, std::vector<RolloutFragment*>& batch,
                           Clock::duration& waited) {
  if (!started_) {
    const int budget =
        thread_budget_ > 0 ? thread_budget_ : tbb::this_task_arena::max_concurrency();
    start(actor_thread_count(settings_.actors, budget, settings_.deterministic));
  }
  batch.clear();
  waited = Clock::duration::zero();
  if (!asynchronous()) {
    const auto begin = Clock::now();
    sample_lock_step(first, batch);
    waited = Clock::now() - begin;
    return;
  }
  for (int j = 0; j < settings_.batch_fragments; ++j) {
    RolloutFragment* fragment = nullptr;
    Clock::duration waited_here{};
    if (!full_->pop(fragment, &waited_here)) {
      std::lock_guard lock(state_mutex_);
      if (error_) std::rethrow_exception(error_);
      throw RunError("the actors stopped before the learner's batch was complete");
    }
    waited += waited_here;
    batch.push_back(fragment);
  }
}

void ActorPool::release(std::vector<RolloutFragment*>& batch) {
  if (asynchronous()) {
    for (RolloutFragment* fragment : batch) free_->push(fragment);  // never full: pool-sized
  }
  batch.clear();
}

void ActorPool::start(int actor_threads) {
  started_ = true;
  const int buffers = actor_threads > 0
                          ? settings_.queue_capacity + actor_threads + settings_.batch_fragments
                          : settings_.batch_fragments;
  for (int k = 0; k < buffers; ++k) {
    buffers_.push_back(std::make_unique<RolloutFragment>(settings_.fragment_steps, fragment_envs_,
                                                         fleet_, obs_size_, max_episode_steps_));
  }
  if (actor_threads == 0) return;
  free_ = std::make_unique<BoundedQueue<RolloutFragment*>>(buffers);
  full_ = std::make_unique<BoundedQueue<RolloutFragment*>>(settings_.queue_capacity);
  for (auto& buffer : buffers_) free_->push(buffer.get());
  actor_threads_ = actor_threads;
  threads_.reserve(actor_threads);
  for (int p = 0; p < actor_threads; ++p) threads_.emplace_back([this, p] { run_thread(p); });
}

void ActorPool::sample_lock_step(int64_t first, std::vector<RolloutFragment*>& batch) {
  const int workers = settings_.actors;
  const int fragments = settings_.batch_fragments;
  for (int j = 0; j < fragments; ++j) batch.push_back(buffers_[j].get());
  // Slot u's actor samples fragments u, u + workers, ... of the batch, in order; distinct
  // slots are distinct actors, so they run in parallel.
  tbb::parallel_for(0, std::min(fragments, workers), [&](int u) {
    FragmentActor& actor = *actors_[(first + u) % workers];
    for (int j = u; j < fragments; j += workers) actor.sample(weights_, *batch[j]);
  });
}

void ActorPool::run_thread(int thread) {
  // The environments' own parallel_for stays on this thread: one thread per actor thread.
  tbb::task_arena serial(1);
  serial.execute([&] {
    try {
      const int stride = actor_threads_;
      for (int k = thread;; k = k + stride < actors() ? k + stride : thread) {
        RolloutFragment* fragment = nullptr;
        if (!free_->pop(fragment)) return;
        {
          std::unique_lock lock(state_mutex_);
          state_changed_.wait(lock, [&] { return !paused_ || stopping_; });
          if (stopping_) return;
          ++sampling_;
        }
        std::exception_ptr error;
        try {
          actors_[k]->sample(weights_, *fragment);
        } catch (...) {
          error = std::current_exception();
        }
        {
          std::lock_guard lock(state_mutex_);
          --sampling_;
        }
        state_changed_.notify_all();
        if (error) std::rethrow_exception(error);
        Clock::duration waited{};
        if (!full_->push(fragment, &waited)) return;
        blocked_ns_.fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(waited).count(),
                              std::memory_order_relaxed);
      }
    } catch (...) {
      fail(std::current_exception());
    }
  });
}

void ActorPool::fail(std::exception_ptr error) {
  {
    std::lock_guard lock(state_mutex_);
    if (!error_) error_ = error;
  }
  state_changed_.notify_all();
  full_->close();  // the learner's pop returns and rethrows
}

ActorPool::Clock::duration ActorPool::take_blocked_time() {
  return std::chrono::nanoseconds(blocked_ns_.exchange(0, std::memory_order_relaxed));
}

void ActorPool::pause() {
  std::unique_lock lock(state_mutex_);
  paused_ = true;
  state_changed_.wait(lock, [&] { return sampling_ == 0; });
}

void ActorPool::resume() {
  {
    std::lock_guard lock(state_mutex_);
    paused_ = false;
  }
  state_changed_.notify_all();
}

void ActorPool::save(h5::Location group) {
  if (asynchronous()) pause();
  try {
    for (const auto& actor : actors_)
      actor->save(h5::require_group(group, actor_group(actor->index())));
  } catch (...) {
    if (asynchronous()) resume();
    throw;
  }
  if (asynchronous()) resume();
}

void ActorPool::load(h5::Location group) {
  for (const auto& actor : actors_) {
    if (!h5::exists(group, actor_group(actor->index())))
      throw UsageError("sampler state: no " + actor_group(actor->index()) +
                       " (the checkpoint has "
                       "fewer actors than train.workers = " +
                       std::to_string(actors()) + ")");
  }
  if (asynchronous()) pause();
  try {
    for (const auto& actor : actors_)
      actor->load(h5::open_group(group, actor_group(actor->index())));
  } catch (...) {
    if (asynchronous()) resume();
    throw;
  }
  if (asynchronous()) resume();
}

void ActorPool::stop() {
  if (!asynchronous()) return;
  {
    std::lock_guard lock(state_mutex_);
    stopping_ = true;
  }
  state_changed_.notify_all();
  full_->close();
  free_->close();
  for (std::thread& t : threads_) t.join();
  threads_.clear();
  actor_threads_ = 0;
}

}  // namespace uavmarl
