// Whether a file in a sweep's folder was made by this sweep: its stored configuration
// (the `config` attribute) against the one the sweep would give it. Keys that say how a
// run runs rather than what it computes (threads, progress output, where the file lies)
// are not compared: rerunning a sweep with --threads 8 skips what --threads 2 finished.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/config/config.h"
#include "core/config/key_differences.h"

namespace uavmarl::sweep {

using config::KeyDifference;  // stored: the value in the file; wanted: this sweep's

// Whether KEY is left out of the comparison: run.threads, run.quiet, run.log_every, run.out.
bool is_how_it_runs(std::string_view key);

// The first key, in schema order, whose values differ; nullopt if none does. Both
// configurations must share one schema.
std::optional<KeyDifference> first_difference(const config::Config& stored,
                                              const config::Config& wanted);

// STORED_INI (a file's `config` attribute, named SOURCE) read into a configuration of
// WANTED's schema and compared with it. A key the schema lacks is a difference too.
std::optional<KeyDifference> stored_difference(std::string_view stored_ini,
                                               const config::Config& wanted,
                                               std::string_view source);

// "results/x/a.h5 holds a run of a different sweep configuration: fleet.size is 8 there
// and 12 here. ..." with what to do about it.
std::string mismatch_message(const std::string& file, const KeyDifference& difference);

}  // namespace uavmarl::sweep
