// The events one stream (GET /api/events) has yet to write, bounded in count and in
// bytes: a client that stops reading must not make the server hold its events without
// end. The events are shared strings (one per change, for every stream), so the bytes
// are what the stream alone keeps alive once the others have sent theirs.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <string>

namespace uavmarl {

class EventQueue {
 public:
  EventQueue(std::size_t max_events, std::size_t max_bytes)
      : max_events_(max_events), max_bytes_(max_bytes) {}

  // Appends EVENT; false, leaving the queue as it was, when that would pass a limit. The
  // limits count the events behind the front one, which may be being written already (the
  // stream's own header, first of all): an event larger than max_bytes still goes in behind
  // it when nothing else waits, since a whole state of a large fleet is one event and the
  // stream must be able to start. So a queue holds at most the event in flight plus
  // max_bytes, or plus one larger event alone.
  bool push(std::shared_ptr<const std::string> event);
  const std::string& front() const { return *events_.front(); }
  void pop();
  void clear();
  bool empty() const { return events_.empty(); }
  std::size_t size() const { return events_.size(); }
  std::size_t bytes() const { return bytes_; }

 private:
  std::size_t max_events_;
  std::size_t max_bytes_;
  std::size_t bytes_ = 0;
  std::deque<std::shared_ptr<const std::string>> events_;
};

}  // namespace uavmarl
