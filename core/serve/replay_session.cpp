#include "core/serve/replay_session.h"

#include <algorithm>
#include <filesystem>
#include <new>

#include "core/error.h"
#include "core/serve/request_json.h"
#include "core/serve/state_json.h"

namespace uavmarl {
namespace {

const ControlGrammar& replay_grammar() {
  static const ControlGrammar grammar{{{"play", {}, {}},
                                       {"resume", {}, {}},
                                       {"pause", {}, {}},
                                       {"step", {"steps"}, {}},
                                       {"seek", {"step"}, {"step"}},
                                       {"episode", {"episode"}, {"episode"}},
                                       {"speed", {"steps_per_second"}, {"steps_per_second"}},
                                       {"reset", {}, {}}}};
  return grammar;
}

}  // namespace

ReplaySession::ReplaySession(const std::string& path, const config::Schema& schema,
                             const ServeSettings& settings)
    : path_(path), playing_(!settings.start_paused), steps_per_second_(settings.steps_per_second) {
  RecordedRun run = read_recorded_run(path, schema);
  env_config_ = run.env;
  scenario_ = std::move(run.scenario);
  policy_ = std::move(run.policy);
  episodes_ = std::move(run.episodes);
  try {
    env_ = std::make_unique<Env>(env_config_, scenario_);
  } catch (const std::bad_alloc&) {
    throw UsageError("--replay: '" + path +
                     "': its stored fleet.size = " + std::to_string(env_config_.fleet_size) +
                     " needs more memory than this machine has");
  }
  trails_ = std::make_unique<Trails>(env_config_.fleet_size, settings.trail_steps);
  rewards_.resize(env_config_.fleet_size);
  for (const RecordedEpisode& episode : episodes_) {
    try {
      verify(episode);
    } catch (const std::logic_error& error) {  // an action the simulator refuses, say
      throw UsageError("--replay: '" + path + "': episode " + std::to_string(episode.episode) +
                       " cannot be replayed (" + error.what() + "); the file is damaged");
    }
  }
  seek(0);
}

void ReplaySession::verify(const RecordedEpisode& episode) {
  const int fleet = env_config_.fleet_size;
  auto check = [&](const int16_t* recorded, int step) {
    for (int i = 0; i < fleet; ++i) {
      const Cell at = env_->uavs()[i].cell;
      if (at.x != recorded[2 * i] || at.y != recorded[2 * i + 1]) {
        throw UsageError(
            "--replay: '" + path_ + "': episode " + std::to_string(episode.episode) +
            " differs from its re-simulation at step " + std::to_string(step) + ": UAV " +
            std::to_string(i) + " recorded at (" + std::to_string(recorded[2 * i]) + ", " +
            std::to_string(recorded[2 * i + 1]) + "), re-simulated at (" + std::to_string(at.x) +
            ", " + std::to_string(at.y) + "); the file comes from other rules or is damaged");
      }
    }
  };
  env_->reset(episode.seed);
  for (int t = 0; t < episode.steps; ++t) {
    check(&episode.positions[static_cast<size_t>(t) * fleet * 2], t);
    env_->step({&episode.actions[static_cast<size_t>(t) * fleet], static_cast<size_t>(fleet)},
               rewards_);
  }
  check(episode.final_positions.data(), episode.steps);
}

void ReplaySession::step_once() {
  const int fleet = env_config_.fleet_size;
  const RecordedEpisode& e = current();
  env_->step({&e.actions[static_cast<size_t>(position_) * fleet], static_cast<size_t>(fleet)},
             rewards_);
  trails_->record(*env_);
  ++position_;
}

void ReplaySession::seek(int target) {
  env_->reset(current().seed);
  trails_->restart(*env_);
  position_ = 0;
  while (position_ < std::min(target, current().steps)) step_once();
  discontinuity_ = true;
}

bool ReplaySession::tick() {
  if (!playing_) return false;
  if (position_ >= current().steps) {
    playing_ = false;  // the end of the episode: stay there
    return true;
  }
  step_once();
  if (position_ >= current().steps) playing_ = false;
  return true;
}

nlohmann::json ReplaySession::state() const {
  nlohmann::json state = state_json(*env_, {"replay", current().episode, current().seed, !playing_,
                                            steps_per_second_, trails_->view()});
  state["replay"] = {{"file", std::filesystem::path(path_).filename().string()},
                     {"policy", policy_},
                     {"episode", current().episode},
                     {"position", position_},
                     {"steps", current().steps},
                     {"playing", playing_}};
  return state;
}

bool ReplaySession::take_discontinuity() {
  const bool was = discontinuity_;
  discontinuity_ = false;
  return was;
}

ApiReply ReplaySession::control(const nlohmann::json& body) {
  const auto parsed = parse_control(body, replay_grammar());
  if (const auto* error = std::get_if<std::string>(&parsed)) return api_error(400, *error);
  const ControlCommand& command = std::get<ControlCommand>(parsed);
  if (command.action == "episode") {
    const auto found = std::find_if(episodes_.begin(), episodes_.end(),
                                    [&](const auto& e) { return e.episode == command.episode; });
    if (found == episodes_.end()) {
      std::string recorded;
      for (const auto& e : episodes_)
        recorded += (recorded.empty() ? "" : ", ") + std::to_string(e.episode);
      return api_error(400, "episode " + std::to_string(command.episode) +
                                " was not recorded; recorded episodes: " + recorded);
    }
    current_ = static_cast<size_t>(found - episodes_.begin());
    seek(0);
  } else if (command.action == "seek") {
    if (command.target_step > current().steps) {
      return api_error(400, "'step' must be in [0, " + std::to_string(current().steps) +
                                "] for episode " + std::to_string(current().episode) + ", got " +
                                std::to_string(command.target_step));
    }
    seek(static_cast<int>(command.target_step));
  } else if (command.action == "play" || command.action == "resume") {
    if (position_ >= current().steps) seek(0);  // play again from the start
    playing_ = true;
  } else if (command.action == "pause") {
    playing_ = false;
  } else if (command.action == "step") {
    playing_ = false;
    for (std::int64_t s = 0; s < command.steps && position_ < current().steps; ++s) step_once();
  } else if (command.action == "speed") {
    steps_per_second_ = command.steps_per_second;
  } else if (command.action == "reset") {
    seek(0);
  }
  return {200,
          {{"ok", true},
           {"action", command.action},
           {"episode", current().episode},
           {"step", position_},
           {"paused", !playing_}}};
}

ApiReply ReplaySession::request(const nlohmann::json&) {
  return api_error(409,
                   "a replay plays what was recorded: requests enter only a live "
                   "simulation (uavmarl serve without --replay)");
}

ApiReply ReplaySession::replay_index() const {
  nlohmann::json episodes = nlohmann::json::array();
  for (const RecordedEpisode& e : episodes_) {
    episodes.push_back(
        {{"episode", e.episode}, {"seed", std::to_string(e.seed)}, {"steps", e.steps}});
  }
  return {200,
          {{"file", std::filesystem::path(path_).filename().string()},
           {"policy", policy_},
           {"fleet_size", env_config_.fleet_size},
           {"episodes", std::move(episodes)},
           {"current",
            {{"episode", current().episode},
             {"position", position_},
             {"steps", current().steps},
             {"playing", playing_},
             {"steps_per_second", steps_per_second_}}}}};
}

}  // namespace uavmarl
