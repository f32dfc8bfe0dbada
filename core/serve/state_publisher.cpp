#include "core/serve/state_publisher.h"

#include "core/serve/state_json.h"

namespace uavmarl {

StatePublisher::StatePublisher(ServeSession& session) : session_(session) {
  session_.take_discontinuity();
  state_ = session_.state();
  state_text_ = std::make_shared<const std::string>(json_text(state_));
}

void StatePublisher::refresh() {
  const bool whole = session_.take_discontinuity();
  nlohmann::json next = session_.state();
  auto text = std::make_shared<const std::string>(json_text(next));
  if (hub_.size() > 0) {
    hub_.broadcast(whole ? frame_event("state", *text)
                         : frame_event("step", json_text(state_delta(state_, next))));
  }
  state_ = std::move(next);
  state_text_ = std::move(text);
}

void StatePublisher::subscribe(std::shared_ptr<EventSink> sink) {
  if (sink->send(frame_event("state", *state_text_))) hub_.add(std::move(sink));
}

}  // namespace uavmarl
