// What an API handler answers: an HTTP status and a JSON body. Refusals carry
// {"error": "..."} and leave the simulation as it was (core/serve/API.md, "Errors").
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace uavmarl {

struct ApiReply {
  int status = 200;
  nlohmann::json body = nlohmann::json::object();
};

inline ApiReply api_error(int status, const std::string& message) {
  return {status, {{"error", message}}};
}

}  // namespace uavmarl
