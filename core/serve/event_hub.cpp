#include "core/serve/event_hub.h"

namespace uavmarl {

std::shared_ptr<const std::string> frame_event(std::string_view name, std::string_view data) {
  std::string framed;
  framed.reserve(name.size() + data.size() + 16);
  framed.append("event: ").append(name).append("\ndata: ").append(data).append("\n\n");
  return std::make_shared<const std::string>(std::move(framed));
}

void EventHub::remove(const EventSink* sink) {
  std::erase_if(sinks_, [&](const std::shared_ptr<EventSink>& s) { return s.get() == sink; });
}

void EventHub::broadcast(const std::shared_ptr<const std::string>& event) {
  // Over a copy: a stream that refuses the event closes, and closing removes it from sinks_.
  const std::vector<std::shared_ptr<EventSink>> sinks = sinks_;
  for (const std::shared_ptr<EventSink>& sink : sinks) {
    if (!sink->send(event)) remove(sink.get());
  }
}

}  // namespace uavmarl
