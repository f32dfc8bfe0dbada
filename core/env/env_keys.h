// The configuration keys of the environment, one per field of EnvConfig (env_config.h names
// each key in a comment), and the conversion from a resolved Config to an EnvConfig.
// The key table in env_keys.cpp binds each key to its field, so a key's default is the
// field's default in EnvConfig, and its validation serves both a Config and an EnvConfig
// built in code.
//
// Sections: grid.*, scenario.* (scenario.file has the alias `scenario`), fleet.size (alias
// `fleet`), uav.*, tasks.* (tasks.arrival_rate has the alias `arrival-rate`), clinic.*,
// comm.*, reward.*, mission.*, obs.*.
#pragma once

#include "core/config/config.h"
#include "core/config/schema.h"
#include "core/env/env_config.h"

namespace uavmarl {

// Declares every environment key, in the order of env_config.h.
void declare_env_keys(config::Schema& schema);

// Reads every environment key of `config` (whose schema must hold them) and checks the
// rules that involve several keys. Throws UsageError naming the keys, their values and
// where they came from, e.g. "tasks.p_critical + tasks.p_urgent + tasks.p_standard must sum
// to 1 (within 1e-9), got 1.1: tasks.p_critical = 0.25 (command line), ...".
EnvConfig env_config_from(const config::Config& config);

// The inverse of env_config_from: sets every environment key of `config` from `env` (origin
// "EnvConfig"), so an EnvConfig built in code can still be written out with to_ini().
void set_env_keys(config::Config& config, const EnvConfig& env);

// Checks an EnvConfig built in code against the same rules: every field against its key's
// declaration, then the rules that involve several keys. Throws UsageError naming the keys.
void validate_env_config(const EnvConfig& env);

}  // namespace uavmarl
