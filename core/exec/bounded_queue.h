// A fixed-capacity blocking FIFO between threads (IMPALA's learner queue, algorithms/README.md
// "Asynchrony"): push() waits while the queue is full, pop() while it is empty,
// and close() wakes every waiter so producers and consumers can stop cleanly, never
// stranded on a full or an empty queue. The ring buffer is sized once, so pushing and
// popping never allocate. Each call can report how long it waited, which is how an
// actor's time blocked on a full queue and a learner's time starved are measured.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace uavmarl {

template <class T>
class BoundedQueue {
 public:
  using Clock = std::chrono::steady_clock;

  explicit BoundedQueue(std::size_t capacity) : items_(capacity) {
    if (capacity == 0) throw std::invalid_argument("BoundedQueue: capacity must be positive");
  }
  BoundedQueue(const BoundedQueue&) = delete;
  BoundedQueue& operator=(const BoundedQueue&) = delete;

  // Waits for room, then appends ITEM; false (ITEM dropped) once the queue is closed.
  // WAITED, when given, receives the time spent waiting for room (zero if there was some).
  bool push(T item, Clock::duration* waited = nullptr) {
    std::unique_lock lock(mutex_);
    if (waited) *waited = Clock::duration::zero();
    if (!closed_ && size_ == items_.size()) {
      const auto start = Clock::now();
      not_full_.wait(lock, [&] { return closed_ || size_ < items_.size(); });
      if (waited) *waited = Clock::now() - start;
    }
    if (closed_) return false;
    items_[(head_ + size_) % items_.size()] = std::move(item);
    ++size_;
    lock.unlock();
    not_empty_.notify_one();
    return true;
  }

  // Waits for an item and moves it into OUT; false once the queue is closed (items still
  // queued at close are dropped: a stopped consumer wants none of them).
  bool pop(T& out, Clock::duration* waited = nullptr) {
    std::unique_lock lock(mutex_);
    if (waited) *waited = Clock::duration::zero();
    if (!closed_ && size_ == 0) {
      const auto start = Clock::now();
      not_empty_.wait(lock, [&] { return closed_ || size_ > 0; });
      if (waited) *waited = Clock::now() - start;
    }
    if (closed_) return false;
    out = std::move(items_[head_]);
    head_ = (head_ + 1) % items_.size();
    --size_;
    lock.unlock();
    not_full_.notify_one();
    return true;
  }

  // Wakes every waiter; later pushes and pops return false.
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    not_full_.notify_all();
    not_empty_.notify_all();
  }

  std::size_t capacity() const { return items_.size(); }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return size_;
  }
  bool closed() const {
    std::lock_guard lock(mutex_);
    return closed_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable not_full_, not_empty_;
  std::vector<T> items_;
  std::size_t head_ = 0, size_ = 0;
  bool closed_ = false;
};

}  // namespace uavmarl
