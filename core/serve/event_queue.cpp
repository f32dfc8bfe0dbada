#include "core/serve/event_queue.h"

namespace uavmarl {

bool EventQueue::push(std::shared_ptr<const std::string> event) {
  // Behind the front event, which may be in flight: what still waits.
  const std::size_t waiting = events_.empty() ? 0 : events_.size() - 1;
  const std::size_t waiting_bytes = events_.empty() ? 0 : bytes_ - events_.front()->size();
  if (waiting > 0 && (waiting >= max_events_ || waiting_bytes + event->size() > max_bytes_)) {
    return false;
  }
  bytes_ += event->size();
  events_.push_back(std::move(event));
  return true;
}

void EventQueue::pop() {
  bytes_ -= events_.front()->size();
  events_.pop_front();
}

void EventQueue::clear() {
  events_.clear();
  bytes_ = 0;
}

}  // namespace uavmarl
