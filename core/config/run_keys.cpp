#include "core/config/run_keys.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "core/config/value_text.h"

namespace uavmarl::config {
namespace {

void declare_eval_keys(Schema& schema) {
  schema.add(count_key("eval.episodes", 100, "episodes", "Evaluation episodes")
                 .at_least(1)
                 .with_alias("episodes"));
  schema.add(count_key("eval.record", 0, "episodes",
                       "Record trajectories of the first K evaluation episodes")
                 .at_least(0)
                 .with_alias("record"));
  schema.add(string_key("eval.policy", "greedy",
                        "Policy to evaluate without a checkpoint: a registered heuristic")
                 .with_alias("policy"));
  schema.add(bool_key("eval.stochastic", false,
                      "Sample actions from the policy instead of taking the most likely")
                 .with_alias("stochastic"));
}

}  // namespace

void declare_run_keys(Schema& schema) {
  schema.add(integer_key("run.seed", 0, "",
                         "Random seed: a run is a function of its configuration and seed")
                 .at_least(0)
                 .with_alias("seed"));
  schema.add(integer_key("run.threads", 0, "threads", "Threads of every pool; 0 = all cores")
                 .at_least(0)
                 .with_alias("threads"));
  schema.add(string_key("run.out", "",
                        "Result file; empty = results/<experiment>/<algorithm>-n<fleet>-"
                        "l<arrival>-s<seed>[-<scenario file stem>][-w<world hash>].h5, the "
                        "hash over the world's keys (scenario, grid, tasks, ...) that differ "
                        "from their defaults, so another preset or scenario gets another name")
                 .with_alias("out"));
  schema.add(string_key("run.experiment", "default",
                        "Experiment name: the folder under results/ of the default output"));
  schema.add(real_key("run.log_every", 10.0, "s",
                      "Seconds between progress log lines when not on a terminal")
                 .above(0)
                 .with_alias("log-every"));
  schema.add(bool_key("run.quiet", false, "Print no progress").with_alias("quiet"));
  declare_eval_keys(schema);
}

RunSettings run_settings_from(const Config& config) {
  RunSettings run;
  run.seed = config.get_int("run.seed");
  run.threads = config.get_int("run.threads");
  run.out = config.get_string("run.out");
  run.experiment = config.get_string("run.experiment");
  run.log_every_s = config.get_real("run.log_every");
  run.quiet = config.get_bool("run.quiet");
  return run;
}

EvalSettings eval_settings_from(const Config& config) {
  EvalSettings eval;
  eval.episodes = config.get_count("eval.episodes");
  eval.record_episodes = config.get_count("eval.record");
  eval.policy = config.get_string("eval.policy");
  eval.stochastic = config.get_bool("eval.stochastic");
  return eval;
}

bool is_world_key(std::string_view key) {
  const std::string_view section = key.substr(0, key.find('.'));
  return std::find(kWorldSections.begin(), kWorldSections.end(), section) != kWorldSections.end();
}

std::string world_name_suffix(const Config& config) {
  std::string suffix;
  const std::string& scenario = config.get_string("scenario.file");
  if (!scenario.empty()) {
    std::string stem = std::filesystem::path(scenario).stem().string();
    for (char& c : stem) {
      const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '+';
      if (!safe) c = '_';
    }
    suffix += "-" + stem;
  }
  // FNV-1a (64 bits) over "key=value\n" of each differing world key, in schema order.
  std::uint64_t hash = 14695981039346656037ull;
  bool differs = false;
  for (const KeySpec& spec : config.schema().keys()) {
    if (!is_world_key(spec.name) || spec.name == "fleet.size" ||
        spec.name == "tasks.arrival_rate") {
      continue;
    }
    const std::string text = config.get_text(spec.name);
    if (text == format_value(spec.default_value, spec.type)) continue;
    differs = true;
    for (const char c : spec.name + "=" + text + "\n") {
      hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    }
  }
  if (differs) {
    std::array<char, 16> hex{};
    std::snprintf(hex.data(), hex.size(), "%08x", static_cast<unsigned>(hash >> 32));
    suffix += "-w" + std::string(hex.data());
  }
  return suffix;
}

std::string output_path(const Config& config, std::string_view algorithm) {
  const std::string& out = config.get_string("run.out");
  if (!out.empty()) return out;
  return "results/" + config.get_string("run.experiment") + "/" + std::string(algorithm) + "-n" +
         std::to_string(config.get_int("fleet.size")) + "-l" +
         format_real(config.get_real("tasks.arrival_rate")) + "-s" +
         std::to_string(config.get_int("run.seed")) + world_name_suffix(config) + ".h5";
}

}  // namespace uavmarl::config
