#include "core/sweep/sweep_spec.h"

#include <algorithm>

#include "core/config/close_matches.h"
#include "core/error.h"
#include "core/sweep/sweep_keys.h"

namespace uavmarl::sweep {
namespace {

constexpr const char* kFleetSize = "fleet.size";
constexpr const char* kArrivalRate = "tasks.arrival_rate";
constexpr const char* kSeed = "run.seed";

// Where a sweep.* value came from, for messages: "--fleet (command line)", "x.ini:4".
std::string where_of(const config::Config& config, std::string_view key) {
  return std::string(key) + " (" + config.origin(key) + ")";
}

// The list under KEY, or the single value of RUN_KEY when the list was never given.
Axis list_axis(const config::Config& config, std::string_view key, const char* run_key,
               bool seeds) {
  Axis axis{run_key, {}};
  const config::KeySpec& spec = *config.schema().find(run_key);
  if (config.is_default(key)) {
    axis.values = {config.get_text(run_key)};
    return axis;
  }
  const std::string& list = config.get_string(key);
  const std::string where = where_of(config, key);
  axis.values = seeds ? parse_seed_values(spec, list, where) : parse_values(spec, list, where);
  return axis;
}

AlgorithmChoice algorithm_choice(const Registry& registry, const std::string& name,
                                 const std::string& where) {
  if (registry.has_algorithm(name)) return {name, CellKind::kLearning};
  if (registry.has_policy(name)) return {name, CellKind::kHeuristic};
  std::vector<std::string> names;
  for (const auto* entry : registry.algorithms()) names.push_back(entry->name);
  for (const auto* entry : registry.policies()) names.push_back(entry->name);
  std::string message = where + ": '" + name + "' is neither a registered algorithm (" +
                        registry.algorithm_names() + ") nor a heuristic policy (" +
                        registry.policy_names() + ")";
  const auto matches = config::close_matches(name, names);
  if (!matches.empty()) message += "; did you mean " + config::join_alternatives(matches) + "?";
  throw UsageError(message);
}

std::vector<AlgorithmChoice> algorithm_list(const config::Config& config,
                                            const Registry& registry) {
  const std::string where = where_of(config, kAlgoKey);
  std::vector<std::string> names;
  if (config.is_default(kAlgoKey)) {
    names = {config.get_string("train.algo")};
  } else {
    // Names are checked against the registry, not a key's type: any text is a candidate.
    const config::KeySpec text_spec = config::string_key("sweep.algo", "", "");
    names = parse_values(text_spec, config.get_string(kAlgoKey), where);
  }
  std::vector<AlgorithmChoice> choices;
  for (const std::string& name : names) choices.push_back(algorithm_choice(registry, name, where));
  return choices;
}

// Why KEY cannot be an axis, or empty if it can.
std::string refusal_for(std::string_view key) {
  if (is_sweep_key(key)) return "a sweep list cannot itself be swept";
  if (key == "train.algo" || key == "eval.policy") return "sweep algorithms with --algo";
  if (key == "run.out" || key == "run.experiment") {
    return "a sweep writes every cell into one folder, results/<run.experiment>/";
  }
  if (key == "run.threads" || key == "run.quiet" || key == "run.log_every") {
    return "it says how cells run, not what they compute";
  }
  return "";
}

// Merges the command line's --axis options over the file's axes, by key.
std::vector<Axis> extra_axes(const config::Config& config,
                             const std::vector<std::string>& axis_options) {
  std::vector<Axis> axes =
      parse_axis_list(config.schema(), config.get_string(kAxisKey), where_of(config, kAxisKey));
  std::vector<std::string> from_options;
  for (const std::string& option : axis_options) {
    Axis axis = parse_axis(config.schema(), option, "--axis");
    if (std::find(from_options.begin(), from_options.end(), axis.key) != from_options.end()) {
      throw UsageError("--axis: key '" + axis.key + "' is swept by two --axis options");
    }
    from_options.push_back(axis.key);
    auto same =
        std::find_if(axes.begin(), axes.end(), [&](const Axis& a) { return a.key == axis.key; });
    if (same != axes.end()) {
      *same = std::move(axis);
    } else {
      axes.push_back(std::move(axis));
    }
  }
  return axes;
}

void check_axes(const std::vector<Axis>& axes) {
  std::vector<std::string> seen;
  for (const Axis& axis : axes) {
    const std::string refusal = refusal_for(axis.key);
    if (!refusal.empty()) {
      throw UsageError("axis '" + axis.key + "' cannot be swept: " + refusal);
    }
    if (std::find(seen.begin(), seen.end(), axis.key) != seen.end()) {
      throw UsageError("axis '" + axis.key + "' is given twice in " + std::string(kAxisKey));
    }
    seen.push_back(axis.key);
  }
}

// An axis over fleet.size, tasks.arrival_rate or run.seed is that key's list, unless the
// list was given too.
void move_list_axes(const config::Config& config, SweepSpec& spec) {
  std::vector<Axis> others;
  for (Axis& axis : spec.extra) {
    Axis* list = axis.key == kFleetSize     ? &spec.fleet
                 : axis.key == kArrivalRate ? &spec.arrival
                 : axis.key == kSeed        ? &spec.seeds
                                            : nullptr;
    if (!list) {
      others.push_back(std::move(axis));
      continue;
    }
    const std::string_view list_key = axis.key == kFleetSize     ? kFleetKey
                                      : axis.key == kArrivalRate ? kArrivalKey
                                                                 : kSeedsKey;
    if (!config.is_default(list_key)) {
      throw UsageError("key '" + axis.key + "' is swept twice: by " + where_of(config, list_key) +
                       " and by an axis");
    }
    *list = std::move(axis);
  }
  spec.extra = std::move(others);
}

}  // namespace

size_t SweepSpec::cell_count() const {
  size_t count =
      algorithms.size() * fleet.values.size() * arrival.values.size() * seeds.values.size();
  for (const Axis& axis : extra) count *= axis.values.size();
  return count;
}

SweepSpec sweep_spec_from(const config::Config& config,
                          const std::vector<std::string>& axis_options, const Registry& registry) {
  SweepSpec spec;
  spec.algorithms = algorithm_list(config, registry);
  spec.fleet = list_axis(config, kFleetKey, kFleetSize, false);
  spec.arrival = list_axis(config, kArrivalKey, kArrivalRate, false);
  spec.seeds = list_axis(config, kSeedsKey, kSeed, true);
  spec.extra = extra_axes(config, axis_options);
  check_axes(spec.extra);
  move_list_axes(config, spec);
  return spec;
}

void store_canonical(config::Config& config, const SweepSpec& spec) {
  std::string algorithms;
  for (const AlgorithmChoice& choice : spec.algorithms) {
    algorithms += (algorithms.empty() ? "" : ",") + choice.name;
  }
  const auto values = [](const Axis& axis) {
    return format_axis(axis).substr(axis.key.size() + 1);
  };
  std::string extra;
  for (const Axis& axis : spec.extra) extra += (extra.empty() ? "" : " ") + format_axis(axis);
  const std::string origin = "sweep";
  config.set(kAlgoKey, algorithms, origin);
  config.set(kFleetKey, values(spec.fleet), origin);
  config.set(kArrivalKey, values(spec.arrival), origin);
  config.set(kSeedsKey, values(spec.seeds), origin);
  config.set(kAxisKey, extra, origin);
}

}  // namespace uavmarl::sweep
