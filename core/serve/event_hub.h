// The open server-sent event streams (GET /api/events) and the events they get: after
// every change the publisher (state_publisher.h) frames one event and the hub hands the
// same shared string to every stream, so N streams cost one serialisation.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/serve/http_types.h"

namespace uavmarl {

// "event: NAME\ndata: DATA\n\n" (DATA holds no newline: it is compact JSON).
std::shared_ptr<const std::string> frame_event(std::string_view name, std::string_view data);

class EventHub {
 public:
  void add(std::shared_ptr<EventSink> sink) { sinks_.push_back(std::move(sink)); }
  // A stream that closed leaves at once: with the clock paused nothing is broadcast, and
  // closed streams waiting for the next broadcast held 20 kB each, for good.
  void remove(const EventSink* sink);
  // Sends EVENT to every stream, dropping those that refuse it.
  void broadcast(const std::shared_ptr<const std::string>& event);
  size_t size() const { return sinks_.size(); }

 private:
  std::vector<std::shared_ptr<EventSink>> sinks_;
};

}  // namespace uavmarl
