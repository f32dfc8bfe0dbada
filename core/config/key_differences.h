// Which keys two configurations of one schema give different values: what a stored
// configuration (a result file's or a checkpoint's) is compared with before it is reused.
// Sweeps (core/sweep/config_difference.h) and environment checkpoints
// (core/checkpoint/vec_env_state.cpp) both compare through here.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/config.h"

namespace uavmarl::config {

// The wanted text of a stored key the schema lacks.
inline constexpr const char* kNoSuchKey = "(no such key)";

struct KeyDifference {
  std::string key;
  std::string stored;  // the stored value, as INI text
  std::string wanted;  // the value of the configuration it is compared with
};

// Keys LEFT_OUT(key) returns true for are not compared (an empty function leaves none out).
using KeyFilter = std::function<bool(std::string_view key)>;

// Every key, in schema order, whose values differ. Both share one schema.
std::vector<KeyDifference> key_differences(const Config& stored, const Config& wanted,
                                           const KeyFilter& left_out = {});

// STORED_INI (named SOURCE in errors) read into a configuration of WANTED's schema, then
// compared with it. A stored key the schema lacks is a difference too (wanted text
// "(no such key)"), listed first; keys not stored take their defaults.
std::vector<KeyDifference> stored_key_differences(std::string_view stored_ini, const Config& wanted,
                                                  std::string_view source,
                                                  const KeyFilter& left_out = {});

}  // namespace uavmarl::config
