#include "core/sweep/config_difference.h"

#include <utility>
#include <vector>

#include "core/error.h"

namespace uavmarl::sweep {

bool is_how_it_runs(std::string_view key) {
  return key == "run.threads" || key == "run.quiet" || key == "run.log_every" || key == "run.out";
}

namespace {

std::optional<KeyDifference> first_of(std::vector<KeyDifference> differences) {
  if (differences.empty()) return std::nullopt;
  return std::move(differences.front());
}

}  // namespace

std::optional<KeyDifference> first_difference(const config::Config& stored,
                                              const config::Config& wanted) {
  return first_of(config::key_differences(stored, wanted, is_how_it_runs));
}

std::optional<KeyDifference> stored_difference(std::string_view stored_ini,
                                               const config::Config& wanted,
                                               std::string_view source) {
  return first_of(config::stored_key_differences(stored_ini, wanted, source, is_how_it_runs));
}

std::string mismatch_message(const std::string& file, const KeyDifference& difference) {
  const auto shown = [](const std::string& text) { return "'" + text + "'"; };
  return "'" + file +
         "' was written by a different sweep configuration (a results folder holding files "
         "from a different sweep configuration): " +
         difference.key + " is " + shown(difference.stored) + " there and " +
         shown(difference.wanted) +
         " here. Rerun with the same configuration, choose another --run.experiment, or pass "
         "--overwrite to redo the sweep's cells";
}

}  // namespace uavmarl::sweep
