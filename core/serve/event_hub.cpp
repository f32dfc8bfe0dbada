#include "core/serve/event_hub.h"

#include <algorithm>

namespace uavmarl {

std::shared_ptr<const std::string> frame_event(std::string_view name, std::string_view data) {
  std::string framed;
  framed.reserve(name.size() + data.size() + 16);
  framed.append("event: ").append(name).append("\ndata: ").append(data).append("\n\n");
  return std::make_shared<const std::string>(std::move(framed));
}

void EventHub::broadcast(const std::shared_ptr<const std::string>& event) {
  sinks_.erase(
      std::remove_if(sinks_.begin(), sinks_.end(),
                     [&](const std::shared_ptr<EventSink>& sink) { return !sink->send(event); }),
      sinks_.end());
}

}  // namespace uavmarl
