// One axis of a sweep: a configuration key and the values it takes, parsed from the
// lists users write (`--fleet 4,8,12`, `--seeds 0-4`, `--axis ppo.lr=1e-3,3e-4`). Each
// value is validated as its key validates it, then kept in the canonical text the key
// writes (`2M` -> `2000000`, `0.20` -> `0.2`), so two spellings of one sweep are one sweep.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/config/key_spec.h"
#include "core/config/schema.h"

namespace uavmarl::sweep {

struct Axis {
  std::string key;                  // the configuration key, "fleet.size"
  std::vector<std::string> values;  // canonical text, in the order given
};

// The values of LIST for SPEC: separated by commas, or by '|' when LIST holds one (for
// values that hold commas themselves, e.g. ppo.hidden=64,64|128,128). Throws UsageError,
// naming WHERE (the option or key the list came from), for an empty list, an empty item,
// a value SPEC refuses, or a value listed twice.
std::vector<std::string> parse_values(const config::KeySpec& spec, std::string_view list,
                                      std::string_view where);

// As parse_values, where an item may also be a range FIRST-LAST of whole numbers
// ("0-4" is 0,1,2,3,4; "0-2,7" is 0,1,2,7).
std::vector<std::string> parse_seed_values(const config::KeySpec& spec, std::string_view list,
                                           std::string_view where);

// "KEY=V1,V2". Throws UsageError for a missing '=', an unknown key (with close matches)
// or a bad list.
Axis parse_axis(const config::Schema& schema, std::string_view text, std::string_view where);

// The sweep.axis value: axes separated by spaces or ';'. Empty text is no axis.
std::vector<Axis> parse_axis_list(const config::Schema& schema, std::string_view text,
                                  std::string_view where);

// "KEY=V1,V2" (with '|' between values when one holds a comma): parse_axis reads it back.
std::string format_axis(const Axis& axis);

}  // namespace uavmarl::sweep
