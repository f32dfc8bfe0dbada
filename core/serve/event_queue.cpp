#include "core/serve/event_queue.h"

namespace uavmarl {

bool EventQueue::push(std::shared_ptr<const std::string> event) {
  if (!events_.empty() && (events_.size() >= max_events_ || bytes_ + event->size() > max_bytes_)) {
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
