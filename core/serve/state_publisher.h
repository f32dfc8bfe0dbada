// The state as the server hands it out. After every change (a step, a request, a control
// command) refresh() serialises the session's state once: GET /api/state then sends the
// cached string, and every event stream gets one event, a delta ("step") or, after a
// new episode or a seek, the whole state ("state").
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/serve/event_hub.h"
#include "core/serve/serve_session.h"

namespace uavmarl {

class StatePublisher {
 public:
  explicit StatePublisher(ServeSession& session);

  void refresh();
  std::shared_ptr<const std::string> state_text() const { return state_text_; }
  // A new stream starts with the whole state.
  void subscribe(std::shared_ptr<EventSink> sink);
  // A stream that closed; it gets nothing more.
  void unsubscribe(const EventSink* sink) { hub_.remove(sink); }
  size_t subscribers() const { return hub_.size(); }

 private:
  ServeSession& session_;
  nlohmann::json state_;
  std::shared_ptr<const std::string> state_text_;
  EventHub hub_;
};

}  // namespace uavmarl
