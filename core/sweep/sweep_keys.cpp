#include "core/sweep/sweep_keys.h"

#include <string>

namespace uavmarl::sweep {
namespace {

// The short option a run key gives up in `sweep`, to the list that sweeps it.
struct MovedAlias {
  std::string_view run_key;
  std::string_view sweep_key;
};
constexpr MovedAlias kMovedAliases[] = {
    {"train.algo", kAlgoKey},
    {"fleet.size", kFleetKey},
    {"tasks.arrival_rate", kArrivalKey},
};

}  // namespace

config::Schema sweep_command_schema(const config::Schema& run_schema) {
  config::Schema with_sweep = run_schema;
  if (!with_sweep.contains(kAlgoKey)) declare_sweep_keys(with_sweep);
  config::Schema result;
  for (config::KeySpec spec : with_sweep.keys()) {
    for (const MovedAlias& moved : kMovedAliases) {
      if (spec.name == moved.run_key) spec.alias.clear();
      if (spec.name == moved.sweep_key) {
        const config::KeySpec* run_key = run_schema.find(moved.run_key);
        if (run_key) spec.alias = run_key->alias;
      }
    }
    if (spec.name == kSeedsKey) spec.alias = "seeds";
    result.add(std::move(spec));
  }
  return result;
}

}  // namespace uavmarl::sweep
