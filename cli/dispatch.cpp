// `uavmarl COMMAND ...`: finds the command and turns every failure into one message and
// an exit code (cli/README.md: 0 done, 1 failed, 2 bad usage or input, 130 interrupted).
#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.h"
#include "core/error.h"
#include "core/version.h"

namespace uavmarl::cli {
namespace {

struct Command {
  const char* name;
  int (*run)(const Args&);
  const char* summary;
};

constexpr Command kCommands[] = {
    {"train", run_train, "train a learning algorithm; curve, checkpoint and evaluation to HDF5"},
    {"eval", run_eval, "evaluate a policy or a checkpoint for E episodes; results to HDF5"},
    {"sweep", run_sweep,
     "run the product of axes (algorithms x fleets x arrival rates x seeds x keys) as cells"},
    {"bench", run_bench,
     "measure simulator, network, training, import and server speed (bench env, nn, train, "
     "osm, serve)"},
    {"list", run_list, "list the registered policies, algorithms and plug-ins"},
    {"scenario", run_scenario, "draw the grid and the facility table; check a scenario file"},
    {"serve", run_serve,
     "the live operations page and JSON API, or the replay of recorded episodes"},
};

void print_usage(std::FILE* stream) {
  std::fprintf(stream, "uavmarl %s: multi-agent RL for UAV medical supply delivery\n\n", version());
  std::fprintf(stream, "usage: uavmarl COMMAND [OPTIONS]\n\ncommands:\n");
  for (const Command& c : kCommands) std::fprintf(stream, "  %-9s %s\n", c.name, c.summary);
  std::fprintf(stream, "  %-9s %s\n", "help", "help CMD: the options of a command");
  std::fprintf(stream, "\nuavmarl CMD --help lists every option with its default and unit.\n");
}

const Command* find_command(const std::string& name) {
  for (const Command& c : kCommands) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

std::string command_names() {
  std::string names;
  for (const Command& c : kCommands) names += (names.empty() ? "" : ", ") + std::string(c.name);
  return names + ", help";
}

int dispatch(const Args& words) {
  if (words.empty()) {
    print_usage(stderr);
    return kExitUsage;
  }
  const std::string& name = words[0];
  if (name == "-h" || name == "--help") {
    print_usage(stdout);
    return kExitOk;
  }
  if (name == "--version") {
    std::printf("uavmarl %s (%s)\n", version(), git_commit());
    return kExitOk;
  }
  if (name == "help") {
    if (words.size() < 2) {
      print_usage(stdout);
      return kExitOk;
    }
    const Command* command = find_command(words[1]);
    if (!command)
      throw UsageError("help: unknown command '" + words[1] +
                       "'; commands are: " + command_names());
    return command->run({"--help"});
  }
  const Command* command = find_command(name);
  if (!command)
    throw UsageError("unknown command '" + name + "'; commands are: " + command_names());
  return command->run(Args(words.begin() + 1, words.end()));
}

}  // namespace

int main_entry(int argc, char** argv) {
  const Args words(argv + 1, argv + argc);
  try {
    return dispatch(words);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "uavmarl: error: %s\n", e.what());
    return kExitUsage;
  } catch (const RunError& e) {
    std::fprintf(stderr, "uavmarl: failed: %s\n", e.what());
    return kExitRunFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uavmarl: internal error: %s\n", e.what());
    return kExitRunFailed;
  }
}

}  // namespace uavmarl::cli
