// Every command the documents show in their sh blocks runs, in order, as a newcomer would run
// them: the README's tour after its main job, and each other document's blocks after the
// README's main job (the state its header assumes), each document in a fresh folder that
// holds the repository's files but no results. A command that exits non-zero fails the test
// with its output, so a guide whose example collides with an earlier one's file, names a
// file nobody wrote or needs a flag it does not show is caught (issue 23 found five).
//
// Budgets are cut by overrides put in place of the written values (or added): training and
// sweeps `--train.env_steps 2k`, evaluations `--episodes 2`, benchmarks a second or one
// repeat, `serve` on `--port 0` stopped by SIGINT once listening (exit 130 expected),
// reproduce-paper.sh with the same budget, train_torch_ppo.py with `--budget-s 2`,
// `--agent-steps 2000` and 5 evaluation episodes. The README says so in its tour.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/docs/markdown.h"
#include "tests/support/run_command.h"

namespace {

namespace fs = std::filesystem;
using uavmarl::test::read_text;

const fs::path kRoot = UAVMARL_SOURCE_DIR;
// Built so that tests/docs/citation_test.cpp sees no citation in this file's names.
const std::string kExt = std::string(".") + "md";
const std::string kSetupPrefix = "bash scripts/setup.sh && bash scripts/build.sh && ";

// The documents whose sh blocks this test runs, and those it does not, with why.
const std::vector<std::string> kRunDocuments = {"README" + kExt,
                                                "core/sweep/README" + kExt,
                                                "core/serve/README" + kExt,
                                                "experiments/paper/README" + kExt,
                                                "core/osm/OSM" + kExt,
                                                "plugins/python/README" + kExt};
const std::map<std::string, std::string> kNotRun = {
    {"experiments/slurm/README" + kExt,
     "its blocks are the job-array script, which tests/slurm/slurm_sweep_test.py submits to a "
     "real Slurm (and tests/docs/readme_sbatch_test.cpp checks is shown whole), and the sbatch "
     "commands, which need a cluster"},
    {"plugins/template/README" + kExt,
     "its commands install into a prefix and build a plug-in out of the tree: "
     "tests/plugins/out_of_tree_test.py runs each of them (install, configure, build, train, "
     "eval, the conformance suite, a plug-in of another API version)"}};

// LINE without a trailing comment (a # after a blank, outside quotes), trailing blanks
// dropped: the test's overrides go after the command's own words.
std::string without_comment(const std::string& line) {
  char quote = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '#' && i > 0 && line[i - 1] == ' ') {
      return line.substr(0, line.find_last_not_of(' ', i - 1) + 1);
    }
  }
  return line;
}

// The command lines of an sh block: comment lines and trailing comments left out, `\`
// continuations joined.
std::vector<std::string> command_lines(const std::string& block) {
  std::vector<std::string> commands;
  std::istringstream lines(block);
  std::string line, pending;
  while (std::getline(lines, line)) {
    if (pending.empty() && (line.empty() || line[0] == '#')) continue;
    line = without_comment(line);
    const auto end = line.find_last_not_of(' ');
    if (end != std::string::npos && line[end] == '\\') {
      pending += line.substr(0, end) + " ";
      continue;
    }
    std::string whole = pending + line;
    pending.clear();
    whole = std::regex_replace(whole, std::regex(" +"), " ");
    commands.push_back(whole);
  }
  return commands;
}

// The sh blocks of a document, as command lines, in order.
std::vector<std::vector<std::string>> sh_blocks(const std::string& markdown) {
  std::vector<std::vector<std::string>> blocks;
  for (const auto& block : uavmarl::test::fenced_blocks(markdown)) {
    if (block.fence == "```sh") blocks.push_back(command_lines(block.text));
  }
  return blocks;
}

std::string escaped(const std::string& name) {
  return std::regex_replace(name, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
}

// COMMAND with the option NAMES (its full name first, then aliases) set to VALUE: the
// written value replaced, or the option appended.
std::string set_option(const std::string& command, const std::vector<std::string>& names,
                       const std::string& value) {
  for (const auto& name : names) {
    const std::regex written("( --" + escaped(name) + ")(=| )(\"[^\"]*\"|[^ ]+)");
    if (std::regex_search(command, written)) {
      return std::regex_replace(command, written, "$1 " + value,
                                std::regex_constants::format_first_only);
    }
  }
  return command + " --" + names[0] + " " + value;
}

enum class Kind { kPlain, kServe, kUnknown };

struct Prepared {
  Kind kind = Kind::kUnknown;
  std::string command;
};

// What the test runs for COMMAND: the command with its budget cut.
Prepared prepare(std::string command) {
  static const std::regex uavmarl(
      "^(\\./build/uavmarl|build/uavmarl|uavmarl) ([a-z]+)( ([a-z]+))?");
  std::smatch m;
  if (std::regex_search(command, m, uavmarl)) {
    const std::string sub = m[2].str(), bench = m[4].str();
    if (sub == "train" || sub == "sweep") {
      command = set_option(command, {"train.env_steps"}, "2k");
      command = set_option(command, {"eval.episodes", "episodes"}, "2");
    } else if (sub == "eval") {
      // No fewer episodes than it records.
      std::smatch record;
      const bool records =
          std::regex_search(command, record, std::regex(" --(eval\\.)?record[ =]([0-9]+)"));
      command = set_option(command, {"eval.episodes", "episodes"},
                           records && std::stoi(record[2].str()) > 2 ? record[2].str() : "2");
    } else if (sub == "serve") {
      return {Kind::kServe, set_option(command, {"serve.port", "port"}, "0")};
    } else if (sub == "bench") {
      command = set_option(command, {"bench.repeats", "repeats"}, "1");
      if (bench == "env") command = set_option(command, {"bench.env_steps"}, "200");
      if (bench == "train") command = set_option(command, {"bench.train_seconds"}, "0.1");
      if (bench == "osm") command = set_option(command, {"bench.osm_nodes"}, "20000");
      if (bench == "serve") command = set_option(command, {"bench.serve_seconds"}, "1");
    }
    return {Kind::kPlain, command};
  }
  if (command.rfind("scripts/reproduce-paper.sh ", 0) == 0) {
    command = set_option(command, {"threads"}, "2");
    command += " --train.env_steps 2k --episodes 2";
    return {Kind::kPlain, command};
  }
  if (command.find("experiments/python/train_torch_ppo.py") != std::string::npos) {
    if (command.find("--budget-s") != std::string::npos) {
      command = set_option(command, {"budget-s"}, "2");
    }
    if (command.find("--agent-steps") != std::string::npos) {
      command = set_option(command, {"agent-steps"}, "2000");
    }
    return {Kind::kPlain, command + " --eval-episodes 5"};
  }
  if (command.rfind("/usr/bin/python3 results/", 0) == 0 ||
      command.rfind("PYTHONPATH=build/python /usr/bin/python3 -c ", 0) == 0) {
    return {Kind::kPlain, command};
  }
  if (std::regex_search(command, std::regex("^[A-Z_]+=\\$\\(.*\\)$"))) {
    return {Kind::kPlain, command};
  }
  return {Kind::kUnknown, command};
}

std::string single_quoted(const std::string& text) {
  return "'" + std::regex_replace(text, std::regex("'"), "'\\''") + "'";
}

// The bash script that runs COMMANDS in order in FOLDER, stopping at the first failure.
std::string script_for(const std::vector<std::string>& commands, const fs::path& folder) {
  std::string script =
      "set -u\ncd " + single_quoted(folder.string()) + "\nexport PATH=\"$PWD/build:$PATH\"\n";
  for (const auto& written : commands) {
    const Prepared run = prepare(written);
    script += "echo " + single_quoted(">>> " + run.command) + "; SECONDS=0\n";
    if (run.kind == Kind::kServe) {
      // Listening, then SIGINT: serve's clean stop is exit 130.
      script += "out=$(timeout --preserve-status -s INT 2 " + run.command +
                " 2>&1); rc=$?; echo \"$out\"\n"
                "if [ $rc -ne 130 ] || ! grep -q 'serving' <<<\"$out\"; then echo " +
                single_quoted("FAILED (not serving, or exit other than 130): " + written) +
                " \"exit $rc\"; exit 1; fi\n";
    } else {
      script += run.command + "\nrc=$?; echo \"<<< $SECONDS s\"; if [ $rc -ne 0 ]; then echo " +
                single_quoted("FAILED: " + written) + " \"exit $rc\"; exit 1; fi\n";
    }
  }
  return script + "echo 'all commands ran'\n";
}

// The README's main job: its first block's command after the set-up and the build.
std::string main_job() {
  const auto blocks = sh_blocks(read_text((kRoot / ("README" + kExt)).string()));
  if (blocks.empty() || blocks[0].size() != 1 || blocks[0][0].rfind(kSetupPrefix, 0) != 0) {
    return "";
  }
  return blocks[0][0].substr(kSetupPrefix.size());
}

// The commands a newcomer runs for DOCUMENT: the README's main job, then its sh blocks (for
// the README, all but its first two: set-up with the main job, and the tests).
std::vector<std::string> commands_of(const std::string& document) {
  std::vector<std::string> commands = {main_job()};
  const auto blocks = sh_blocks(read_text((kRoot / document).string()));
  const size_t first = document == "README" + kExt ? 2 : 0;
  for (size_t b = first; b < blocks.size(); ++b) {
    commands.insert(commands.end(), blocks[b].begin(), blocks[b].end());
  }
  return commands;
}

// A folder with the repository's files and none of its results: links to each top-level
// folder, the built tree, and results/ holding links to its scripts and references only.
void make_newcomer_folder(const fs::path& folder) {
  for (const char* name :
       {"cli", "core", "algorithms", "plugins", "experiments", "tests", "scripts"}) {
    fs::create_directory_symlink(kRoot / name, folder / name);
  }
  fs::create_directory_symlink(fs::path(UAVMARL_BINARY).parent_path(), folder / "build");
  fs::create_directory(folder / "results");
  for (const auto& entry : fs::directory_iterator(kRoot / "results")) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() || name == "reference") {
      if (entry.is_directory()) {
        fs::create_directory_symlink(entry.path(), folder / "results" / name);
      } else {
        fs::create_symlink(entry.path(), folder / "results" / name);
      }
    }
  }
}

TEST(DocsCommands, EveryDocumentWithShBlocksIsRunOrSaysWhyNot) {
  std::set<std::string> listed(kRunDocuments.begin(), kRunDocuments.end());
  for (const auto& [document, why] : kNotRun) listed.insert(document);
  std::vector<fs::path> documents = {kRoot / ("README" + kExt)};
  for (const char* dir :
       {"core", "algorithms", "cli", "plugins", "results", "experiments", "scripts"}) {
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / dir)) {
      if (entry.is_regular_file() && entry.path().extension() == kExt) documents.push_back(entry);
    }
  }
  for (const auto& path : documents) {
    const std::string name = fs::relative(path, kRoot).string();
    if (sh_blocks(read_text(path.string())).empty()) continue;
    EXPECT_TRUE(listed.count(name) > 0)
        << name << " shows sh blocks that no test runs: add it to kRunDocuments";
  }
  for (const auto& document : kRunDocuments) {
    EXPECT_TRUE(fs::exists(kRoot / document)) << document;
  }
}

TEST(DocsCommands, ReadsTheReadmesMainJobAndEveryCommandKind) {
  EXPECT_EQ(main_job().rfind("./build/uavmarl train --config experiments/quick/", 0), 0u)
      << main_job();
  for (const auto& document : kRunDocuments) {
    for (const auto& command : commands_of(document)) {
      EXPECT_NE(prepare(command).kind, Kind::kUnknown)
          << document << ": the test does not know how to run `" << command << "`";
    }
  }
}

TEST(DocsCommands, OverridesReplaceTheWrittenValueOrAreAdded) {
  EXPECT_EQ(prepare("./build/uavmarl eval --policy greedy --episodes 1000").command,
            "./build/uavmarl eval --policy greedy --episodes 2");
  EXPECT_EQ(prepare("uavmarl train --algo ppo --train.env_steps 1M --fleet 4").command,
            "uavmarl train --algo ppo --train.env_steps 2k --fleet 4 --eval.episodes 2");
  EXPECT_EQ(prepare("./build/uavmarl serve --token \"$TOKEN\" --port 8080").command,
            "./build/uavmarl serve --token \"$TOKEN\" --port 0");
  EXPECT_EQ(prepare("./build/uavmarl serve --replay x.h5").kind, Kind::kServe);
  EXPECT_EQ(prepare("uavmarl eval --record 5 --out x.h5").command,
            "uavmarl eval --record 5 --out x.h5 --eval.episodes 5");
  EXPECT_EQ(prepare("rm -rf results").kind, Kind::kUnknown);
  EXPECT_EQ(command_lines("# a comment\na \\\n   b\nc   # why\nd '#' \"x # y\"\n"),
            (std::vector<std::string>{"a b", "c", "d '#' \"x # y\""}));
}

// Documents whose commands do not build on each other (each needs only the main job): each
// command runs in a folder of its own, as a test of its own, so that ctest runs them side by
// side and each stays within the per-test time limit.
const std::set<std::string> kCommandsApart = {"experiments/paper/README" + kExt};

struct Part {
  std::string document;
  int command = -1;  // the one command run after the main job, or -1: all, in order
};

std::vector<Part> parts() {
  std::vector<Part> all;
  for (const auto& document : kRunDocuments) {
    if (kCommandsApart.count(document) == 0) {
      all.push_back({document, -1});
      continue;
    }
    const auto commands = commands_of(document);
    for (size_t c = 1; c < commands.size(); ++c) all.push_back({document, static_cast<int>(c)});
  }
  return all;
}

class DocumentCommands : public ::testing::TestWithParam<Part> {};

TEST_P(DocumentCommands, RunInOrderInAFreshFolder) {
  const uavmarl::test::ScratchDir dir;
  const fs::path folder = dir.path();
  make_newcomer_folder(folder);
  auto commands = commands_of(GetParam().document);
  ASSERT_GT(commands.size(), 1u);
  if (GetParam().command >= 0) {
    ASSERT_LT(static_cast<size_t>(GetParam().command), commands.size());
    commands = {commands[0], commands[GetParam().command]};
  }
  const fs::path script = folder / "commands.sh";
  {
    std::ofstream out(script);
    out << script_for(commands, folder);
  }
  const auto r = uavmarl::test::run_shell("bash " + single_quoted(script.string()) + " 2>&1");
  // UAVMARL_DOCS_SHOW=1 prints what ran, also when it passed.
  if (std::getenv("UAVMARL_DOCS_SHOW") != nullptr) std::cout << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("all commands ran"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Documents, DocumentCommands, ::testing::ValuesIn(parts()),
                         [](const auto& info) {
                           std::string name = info.param.document;
                           if (info.param.command >= 0) {
                             name += "_command" + std::to_string(info.param.command);
                           }
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

}  // namespace
