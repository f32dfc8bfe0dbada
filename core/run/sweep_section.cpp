#include "core/run/sweep_section.h"

#include <string>

namespace uavmarl::sweep {

void declare_sweep_keys(config::Schema& schema) {
  schema.add(config::string_key(
      std::string(kAlgoKey), "",
      "Sweep: algorithms and heuristic policies, comma-separated; empty = train.algo"));
  schema.add(config::string_key(std::string(kFleetKey), "",
                                "Sweep: fleet sizes, comma-separated; empty = fleet.size"));
  schema.add(
      config::string_key(std::string(kArrivalKey), "",
                         "Sweep: task arrival rates, comma-separated; empty = tasks.arrival_rate"));
  schema.add(
      config::string_key(std::string(kSeedsKey), "",
                         "Sweep: seeds, comma-separated, or ranges such as 0-4; empty = run.seed"));
  schema.add(config::string_key(
      std::string(kAxisKey), "",
      "Sweep: more axes, KEY=V1,V2 each, separated by spaces ('|' between values that "
      "hold commas)"));
}

bool is_sweep_key(std::string_view name) { return name.starts_with("sweep."); }

}  // namespace uavmarl::sweep
