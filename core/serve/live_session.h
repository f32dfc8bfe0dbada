// The live simulation of `uavmarl serve`: one Env stepped by a policy at the clock's
// pace, which operators steer: requests enter as tasks (Env::inject_task), and control
// commands pause, resume, step and reset it (core/serve/API.md). When an episode ends it
// either resets with the next seed or pauses, as serve.episode_end says.
#pragma once

#include <memory>
#include <vector>

#include "core/env/env.h"
#include "core/policy.h"
#include "core/serve/serve_keys.h"
#include "core/serve/serve_session.h"
#include "core/serve/trails.h"

namespace uavmarl {

class LiveSession : public ServeSession {
 public:
  // MAKE_POLICY builds the acting policy (most likely actions unless STOCHASTIC).
  LiveSession(const EnvConfig& env_config, std::shared_ptr<const Scenario> scenario,
              const PolicyFactory& make_policy, const ServeSettings& settings,
              bool stochastic = false);

  bool tick() override;
  bool running() const override { return !paused_; }
  double steps_per_second() const override { return steps_per_second_; }
  nlohmann::json state() const override;
  bool take_discontinuity() override;
  ApiReply control(const nlohmann::json& body) override;
  ApiReply request(const nlohmann::json& body) override;
  ApiReply replay_index() const override;

  const Env& env() const { return env_; }
  std::uint64_t steps_played() const { return steps_played_; }

 private:
  void begin_episode(std::uint64_t seed);
  void play_step();
  // After an episode's last step: a new episode, or a pause (serve.episode_end).
  void end_episode();

  EnvConfig env_config_;
  std::shared_ptr<const Scenario> scenario_;
  Env env_;
  std::unique_ptr<Policy> policy_;
  ServeSettings settings_;
  double steps_per_second_ = 1.0;
  bool paused_ = false;
  bool discontinuity_ = true;
  int episode_ = -1;  // begin_episode counts from 0
  std::uint64_t seed_ = 0;
  std::uint64_t steps_played_ = 0;
  Trails trails_;
  std::vector<float> observations_;
  std::vector<int8_t> actions_;
  std::vector<float> rewards_;
};

}  // namespace uavmarl
