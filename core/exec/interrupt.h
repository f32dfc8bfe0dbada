// SIGINT and SIGTERM (Ctrl-C, a batch scheduler's time limit) become a flag that long
// work polls at its safe points, so it can checkpoint and exit cleanly with 130 instead
// of dying mid-write. Boost.Asio's signal_set, serviced on a background thread.
#pragma once

#include <atomic>
#include <memory>

namespace uavmarl {

class InterruptWatch {
 public:
  InterruptWatch();   // starts watching SIGINT and SIGTERM
  ~InterruptWatch();  // restores the default handling
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;

  bool requested() const { return flag_.load(std::memory_order_relaxed); }
  const std::atomic<bool>* flag() const { return &flag_; }
  int signal_number() const { return signal_.load(); }

 private:
  struct Impl;
  std::atomic<bool> flag_{false};
  std::atomic<int> signal_{0};
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavmarl
