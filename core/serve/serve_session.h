// What the HTTP layer serves: a simulation that a clock advances and clients read and
// steer. Two kinds: a live simulation driven by a policy (live_session.h) and the replay
// of recorded episodes (replay_session.h). All calls come from the one thread that runs
// the server (http_server.h), so a session needs no locks and every read is consistent.
#pragma once

#include <nlohmann/json.hpp>

#include "core/serve/api_reply.h"

namespace uavmarl {

class ServeSession {
 public:
  virtual ~ServeSession() = default;

  // One tick of the clock: at most one simulated step (or an episode change). True when
  // the state changed.
  virtual bool tick() = 0;
  // Whether the clock should tick (not paused), and how often.
  virtual bool running() const = 0;
  virtual double steps_per_second() const = 0;

  virtual nlohmann::json state() const = 0;
  // True once after a change the page cannot apply as a delta (a new episode, a seek):
  // the next event carries the whole state.
  virtual bool take_discontinuity() = 0;

  // POST /api/control, POST /api/requests, GET /api/replay. Refusals change nothing.
  virtual ApiReply control(const nlohmann::json& body) = 0;
  virtual ApiReply request(const nlohmann::json& body) = 0;
  virtual ApiReply replay_index() const = 0;
};

}  // namespace uavmarl
