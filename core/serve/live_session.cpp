#include "core/serve/live_session.h"

#include "core/serve/request_json.h"
#include "core/serve/state_json.h"

namespace uavmarl {
namespace {

// serve.arrivals = off: no random patient arrivals, so only operators (and the clinics'
// restocks, part of the rules) create tasks.
EnvConfig with_arrivals(EnvConfig config, bool arrivals) {
  if (!arrivals) config.arrival_rate = 0.0;
  return config;
}

const ControlGrammar& live_grammar() {
  static const ControlGrammar grammar{{{"pause", {}, {}},
                                       {"resume", {}, {}},
                                       {"step", {"steps"}, {}},
                                       {"reset", {"seed"}, {}},
                                       {"speed", {"steps_per_second"}, {"steps_per_second"}}}};
  return grammar;
}

}  // namespace

LiveSession::LiveSession(const EnvConfig& env_config, std::shared_ptr<const Scenario> scenario,
                         const PolicyFactory& make_policy, const ServeSettings& settings,
                         bool stochastic)
    : env_config_(with_arrivals(env_config, settings.arrivals)),
      scenario_(std::move(scenario)),
      env_(env_config_, scenario_),
      settings_(settings),
      steps_per_second_(settings.steps_per_second),
      paused_(settings.start_paused),
      trails_(env_config_.fleet_size, settings.trail_steps),
      observations_(static_cast<size_t>(env_.fleet_size()) * env_.observation_size()),
      actions_(env_.fleet_size()),
      rewards_(env_.fleet_size()) {
  policy_ = make_policy(PolicyContext{env_config_, *scenario_, stochastic});
  begin_episode(settings.seed);
}

void LiveSession::begin_episode(std::uint64_t seed) {
  seed_ = seed;
  ++episode_;
  env_.reset(seed);
  policy_->begin_episode(env_, seed);
  trails_.restart(env_);
  discontinuity_ = true;
}

void LiveSession::play_step() {
  env_.write_observations(observations_);
  policy_->act(env_, observations_, actions_);
  env_.step(actions_, rewards_);
  trails_.record(env_);
  ++steps_played_;
}

void LiveSession::end_episode() {
  if (settings_.episode_end == EpisodeEnd::kPause) {
    paused_ = true;
  } else {
    begin_episode(seed_ + 1);
  }
}

bool LiveSession::tick() {
  if (paused_) return false;
  if (env_.done()) {
    end_episode();
    return true;
  }
  play_step();
  return true;
}

nlohmann::json LiveSession::state() const {
  nlohmann::json state =
      state_json(env_, {"live", episode_, seed_, paused_, steps_per_second_, trails_.view()});
  state["steps_played"] = steps_played_;  // across episodes: the clock's achieved pace
  return state;
}

bool LiveSession::take_discontinuity() {
  const bool was = discontinuity_;
  discontinuity_ = false;
  return was;
}

ApiReply LiveSession::control(const nlohmann::json& body) {
  const auto parsed = parse_control(body, live_grammar());
  if (const auto* error = std::get_if<std::string>(&parsed)) return api_error(400, *error);
  const ControlCommand& command = std::get<ControlCommand>(parsed);
  if (command.action == "pause") {
    paused_ = true;
  } else if (command.action == "resume") {
    if (env_.done() && settings_.episode_end == EpisodeEnd::kPause) begin_episode(seed_ + 1);
    paused_ = false;
  } else if (command.action == "step") {
    // Stepping is for looking closely: it pauses the clock and plays N steps now,
    // stopping at the episode's end.
    paused_ = true;
    for (std::int64_t s = 0; s < command.steps && !env_.done(); ++s) play_step();
  } else if (command.action == "reset") {
    begin_episode(command.seed.value_or(seed_ + 1));
  } else if (command.action == "speed") {
    steps_per_second_ = command.steps_per_second;
  }
  return {200,
          {{"ok", true},
           {"action", command.action},
           {"step", env_.step_count()},
           {"episode", episode_},
           {"seed", std::to_string(seed_)},
           {"paused", paused_}}};
}

ApiReply LiveSession::request(const nlohmann::json& body) {
  const auto parsed = parse_operator_request(body, *scenario_);
  if (const auto* error = std::get_if<std::string>(&parsed)) return api_error(400, *error);
  const OperatorRequest& request = std::get<OperatorRequest>(parsed);
  if (env_.done()) {
    return api_error(409,
                     "the episode is over; reset it (POST /api/control {\"action\": "
                     "\"reset\"}) before entering requests");
  }
  const int active = static_cast<int>(env_.active_tasks().size());
  if (active >= env_config_.max_active) {
    return api_error(409, std::to_string(active) + " tasks are active, tasks.max_active = " +
                              std::to_string(env_config_.max_active) + "; try again later");
  }
  // Enters now, between steps: the next step's observations and policy see it, and its
  // deadline is its class's from the current step.
  const int id = env_.inject_task(request.clinic, request.urgency);
  const Task& task = *env_.find_task(id);
  return {201,
          {{"id", id},
           {"clinic", scenario_->clinics()[request.clinic].name},
           {"urgency", urgency_name(request.urgency)},
           {"created_step", task.created_step},
           {"deadline_step", task.deadline_step}}};
}

ApiReply LiveSession::replay_index() const {
  return api_error(404,
                   "no replay: this server runs a live simulation (uavmarl serve --replay "
                   "FILE.h5 serves recorded episodes)");
}

}  // namespace uavmarl
