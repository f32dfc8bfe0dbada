// `uavmarl serve --replay FILE.h5`: the episodes an evaluation recorded (uavmarl eval
// --record K; results/README.md, /eval/trajectories) played back on the live page. Each
// episode is re-simulated, not redrawn: the Env is rebuilt from the file's own stored
// configuration, reset with the episode's seed and stepped with the recorded actions, so
// a replayed state is the whole state (tasks, deadlines, metrics) and live and replay
// share one serialiser. Opening the file re-simulates every recorded episode once and
// refuses a file whose recorded positions differ from the re-simulation.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/config/schema.h"
#include "core/env/env.h"
#include "core/serve/replay_file.h"
#include "core/serve/serve_keys.h"
#include "core/serve/serve_session.h"
#include "core/serve/trails.h"

namespace uavmarl {

class ReplaySession : public ServeSession {
 public:
  // Reads PATH with SCHEMA (every key its stored configuration may name). Throws
  // UsageError naming the file for a file that is not an evaluation result, one without
  // recorded trajectories (run uavmarl eval --record K), or one whose re-simulation does
  // not match its recorded positions.
  ReplaySession(const std::string& path, const config::Schema& schema,
                const ServeSettings& settings);

  bool tick() override;
  bool running() const override { return playing_; }
  double steps_per_second() const override { return steps_per_second_; }
  nlohmann::json state() const override;
  bool take_discontinuity() override;
  ApiReply control(const nlohmann::json& body) override;
  ApiReply request(const nlohmann::json& body) override;
  ApiReply replay_index() const override;

  const Env& env() const { return *env_; }
  int position() const { return position_; }
  const std::vector<RecordedEpisode>& episodes() const { return episodes_; }

 private:
  void verify(const RecordedEpisode& episode);
  // Re-simulates the current episode from its start to step TARGET.
  void seek(int target);
  void step_once();
  const RecordedEpisode& current() const { return episodes_[current_]; }

  std::string path_;
  std::string policy_;
  EnvConfig env_config_;
  std::shared_ptr<const Scenario> scenario_;
  std::unique_ptr<Env> env_;
  std::vector<RecordedEpisode> episodes_;
  size_t current_ = 0;
  int position_ = 0;  // steps played of the current episode
  bool playing_ = true;
  bool discontinuity_ = true;
  double steps_per_second_ = 1.0;
  std::unique_ptr<Trails> trails_;
  std::vector<float> rewards_;
};

}  // namespace uavmarl
