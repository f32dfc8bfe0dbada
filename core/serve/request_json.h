// Parsing and validation of the bodies clients POST (core/serve/API.md): an operator's
// request and a control command. Everything is checked before anything changes: a body
// that is not a JSON object, a missing or unknown field, a value of the wrong type or out
// of range is refused with a message naming the field and what is allowed, so the caller
// answers 400 and the state stays as it was.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/env/env_config.h"
#include "core/env/scenario.h"

namespace uavmarl {

// The JSON object in BODY, or the reason it is not one.
std::variant<nlohmann::json, std::string> parse_json_object(std::string_view body);

// POST /api/requests: {"clinic": NAME, "urgency": "critical"|"urgent"|"standard"}.
struct OperatorRequest {
  int clinic = 0;  // index into Scenario::clinics()
  Urgency urgency = Urgency::kStandard;
};
std::variant<OperatorRequest, std::string> parse_operator_request(const nlohmann::json& body,
                                                                  const Scenario& scenario);

// POST /api/control: {"action": A, ...}; which fields each action takes is in core/serve/API.md.
struct ControlCommand {
  std::string action;
  std::int64_t steps = 1;             // step
  std::optional<std::uint64_t> seed;  // reset (live)
  std::int64_t target_step = 0;       // seek (replay)
  std::int64_t episode = 0;           // episode (replay)
  double steps_per_second = 0.0;      // speed
};
struct ControlGrammar {
  // action -> the fields it admits besides "action" (each optional unless listed in
  // required).
  struct Action {
    std::string name;
    std::vector<std::string> fields;
    std::vector<std::string> required;
  };
  std::vector<Action> actions;
};
std::variant<ControlCommand, std::string> parse_control(const nlohmann::json& body,
                                                        const ControlGrammar& grammar);

}  // namespace uavmarl
