#include "core/serve/request_json.h"

#include <algorithm>
#include <limits>

#include "core/serve/clock_limits.h"
#include "core/serve/json_guard.h"
#include "core/serve/state_json.h"

namespace uavmarl {
namespace {

using nlohmann::json;

constexpr std::int64_t kMaxStepsPerCommand = 100000;

std::string clinic_names(const Scenario& scenario) {
  std::string names;
  for (const Facility& f : scenario.clinics()) names += (names.empty() ? "" : ", ") + f.name;
  return names;
}

std::string type_of(const json& value) { return value.type_name(); }

// The first field of BODY not in ALLOWED, if any.
std::optional<std::string> unknown_field(const json& body,
                                         const std::vector<std::string>& allowed) {
  for (const auto& [key, value] : body.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) return key;
  }
  return std::nullopt;
}

std::string list(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out.empty() ? "none" : out;
}

// An integer field in [MIN, MAX]; a JSON real with a fractional part is refused.
std::variant<std::int64_t, std::string> integer_field(const json& body, const std::string& name,
                                                      std::int64_t min, std::int64_t max) {
  const json& value = body.at(name);
  if (!value.is_number_integer()) {
    return "'" + name + "' must be an integer, got " + describe_json_value(value);
  }
  if (value.is_number_unsigned() && value.get<std::uint64_t>() > static_cast<std::uint64_t>(max)) {
    return "'" + name + "' must be in [" + std::to_string(min) + ", " + std::to_string(max) +
           "], got " + describe_json_value(value);
  }
  const auto v = value.get<std::int64_t>();
  if (v < min || v > max) {
    return "'" + name + "' must be in [" + std::to_string(min) + ", " + std::to_string(max) +
           "], got " + describe_json_value(value);
  }
  return v;
}

}  // namespace

std::variant<nlohmann::json, std::string> parse_json_object(std::string_view body) {
  if (auto problem = json_shape_problem(body)) return *problem;
  json value = json::parse(body.begin(), body.end(), nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) return std::string("the body is not valid JSON");
  if (!value.is_object()) return "the body must be a JSON object, got " + type_of(value);
  return value;
}

std::variant<OperatorRequest, std::string> parse_operator_request(const nlohmann::json& body,
                                                                  const Scenario& scenario) {
  if (auto field = unknown_field(body, {"clinic", "urgency"})) {
    return "unknown field " + quoted_text(*field) + "; a request has 'clinic' and 'urgency'";
  }
  if (!body.contains("clinic")) return std::string("missing field 'clinic' (a clinic's name)");
  if (!body.contains("urgency"))
    return std::string("missing field 'urgency' (critical, urgent or standard)");
  const json& clinic = body["clinic"];
  if (!clinic.is_string()) return "'clinic' must be a string, got " + type_of(clinic);
  const json& urgency = body["urgency"];
  if (!urgency.is_string()) return "'urgency' must be a string, got " + type_of(urgency);
  OperatorRequest request;
  const auto& name = clinic.get_ref<const std::string&>();
  const auto& clinics = scenario.clinics();
  const auto found = std::find_if(clinics.begin(), clinics.end(),
                                  [&](const Facility& f) { return f.name == name; });
  if (found == clinics.end()) {
    return "unknown clinic " + quoted_text(name) + "; clinics are: " + clinic_names(scenario);
  }
  request.clinic = static_cast<int>(found - clinics.begin());
  const auto parsed = urgency_from_name(urgency.get_ref<const std::string&>());
  if (!parsed) {
    return "unknown urgency " + quoted_text(urgency.get_ref<const std::string&>()) +
           "; urgencies are: critical, urgent, standard";
  }
  request.urgency = *parsed;
  return request;
}

std::variant<ControlCommand, std::string> parse_control(const nlohmann::json& body,
                                                        const ControlGrammar& grammar) {
  std::vector<std::string> action_names;
  for (const auto& a : grammar.actions) action_names.push_back(a.name);
  if (!body.contains("action")) return "missing field 'action'; actions are: " + list(action_names);
  const json& action = body["action"];
  if (!action.is_string()) return "'action' must be a string, got " + type_of(action);
  const auto found =
      std::find_if(grammar.actions.begin(), grammar.actions.end(),
                   [&](const auto& a) { return a.name == action.get<std::string>(); });
  if (found == grammar.actions.end()) {
    return "unknown action " + quoted_text(action.get_ref<const std::string&>()) +
           "; actions are: " + list(action_names);
  }
  std::vector<std::string> allowed = found->fields;
  allowed.push_back("action");
  if (auto field = unknown_field(body, allowed)) {
    return "unknown field " + quoted_text(*field) + " for action '" + found->name +
           "'; it takes: " + list(found->fields);
  }
  for (const std::string& field : found->required) {
    if (!body.contains(field)) return "action '" + found->name + "' needs field '" + field + "'";
  }
  ControlCommand command;
  command.action = found->name;
  if (body.contains("steps")) {
    auto v = integer_field(body, "steps", 1, kMaxStepsPerCommand);
    if (auto* error = std::get_if<std::string>(&v)) return *error;
    command.steps = std::get<std::int64_t>(v);
  }
  if (body.contains("seed")) {
    const json& seed = body["seed"];
    if (!seed.is_number_integer() ||
        (seed.is_number_integer() && !seed.is_number_unsigned() && seed.get<std::int64_t>() < 0)) {
      return "'seed' must be a non-negative integer, got " + describe_json_value(seed);
    }
    command.seed = seed.get<std::uint64_t>();
  }
  if (body.contains("step")) {
    auto v = integer_field(body, "step", 0, std::numeric_limits<int>::max());
    if (auto* error = std::get_if<std::string>(&v)) return *error;
    command.target_step = std::get<std::int64_t>(v);
  }
  if (body.contains("episode")) {
    auto v = integer_field(body, "episode", 0, std::numeric_limits<int>::max());
    if (auto* error = std::get_if<std::string>(&v)) return *error;
    command.episode = std::get<std::int64_t>(v);
  }
  if (body.contains("steps_per_second")) {
    const json& speed = body["steps_per_second"];
    if (!speed.is_number() || !steps_per_second_allowed(speed.get<double>())) {
      return "'steps_per_second' must be a number in " + steps_per_second_range() + ", got " +
             describe_json_value(speed);
    }
    command.steps_per_second = speed.get<double>();
  }
  return command;
}

}  // namespace uavmarl
