// Every document the sources cite is in the repository. Code comments, README, experiment
// files, scripts and the figures script cite rule books by name ("core/env/RULES.md section
// 4", "algorithms/README.md", "README.md#layout"); a clone has nothing else to read, so a
// citation of a file that is not in the tree (or of the old spec names, which lived outside
// it) is a broken promise. The test walks the source tree, finds every token ending in the
// markdown extension, and fails naming file:line for each one it cannot resolve, relative
// to the citing file's folder or to the repository root.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = fs::path(UAVMARL_SOURCE_DIR);

// The extension, built so that this file's own text cites nothing.
const std::string kExt = std::string(".") + "md";

// Files the project writes, not documents it cites: results/plot_sweep.py writes a markdown
// table into the figures folder.
const std::set<std::string> kWrittenOutputs = {"table" + kExt};

// The spec's names from before the documents moved into the repository.
const std::array<std::string, 5> kOldNames = {"environment" + kExt, "algorithms" + kExt,
                                              "results" + kExt, "cli" + kExt, "STYLE" + kExt};

bool scanned_file(const fs::path& path) {
  static const std::set<std::string> extensions = {".h",   ".hpp", ".cpp", ".cc",  ".py", ".sh",
                                                   ".ini", ".txt", ".in",  ".csv", kExt};
  return extensions.count(path.extension().string()) > 0 || path.filename() == "CMakeLists.txt";
}

// Sources to scan: the named folders (build output and dot-folders left out) and README.
std::vector<fs::path> files_to_scan() {
  std::vector<fs::path> files = {kRoot / ("README" + kExt)};
  for (const char* dir :
       {"core", "algorithms", "cli", "plugins", "results", "experiments", "scripts", "tests"}) {
    const fs::path top = kRoot / dir;
    if (!fs::is_directory(top)) continue;
    for (auto it = fs::recursive_directory_iterator(top); it != fs::recursive_directory_iterator();
         ++it) {
      const std::string name = it->path().filename().string();
      if (it->is_directory() && (name.rfind(".", 0) == 0 || name.rfind("build", 0) == 0)) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file() && scanned_file(it->path())) files.push_back(it->path());
    }
  }
  return files;
}

// The cited names on one line: a path-like token ending in the extension, then an optional
// #anchor, not followed by more name characters.
std::vector<std::string> cited_names(const std::string& line) {
  static const std::regex token("[A-Za-z0-9_./-]*[A-Za-z0-9_-]\\" + kExt +
                                "(#[A-Za-z0-9_-]+)?(?![A-Za-z0-9_])");
  std::vector<std::string> names;
  for (auto it = std::sregex_iterator(line.begin(), line.end(), token);
       it != std::sregex_iterator(); ++it) {
    std::string name = it->str();
    if (const auto hash = name.find('#'); hash != std::string::npos) name.resize(hash);
    names.push_back(name);
  }
  return names;
}

bool inside_repository(const fs::path& path) {
  const fs::path canonical = fs::weakly_canonical(path);
  const fs::path root = fs::weakly_canonical(kRoot);
  const auto rel = canonical.lexically_relative(root);
  return !rel.empty() && rel.native().rfind("..", 0) != 0 && fs::is_regular_file(canonical);
}

// Empty when NAME, cited by FILE, is a file of the repository; else why not.
std::string check_citation(const std::string& name, const fs::path& file) {
  for (const std::string& old : kOldNames) {
    if (name == old) return "bare '" + name + "': the spec file is not in the repository";
  }
  if (kWrittenOutputs.count(fs::path(name).filename().string()) > 0) return "";
  std::string relative = name;
  while (relative.rfind("./", 0) == 0) relative.erase(0, 2);
  if (!relative.empty() && relative[0] == '/') {
    return "'" + name + "' is an absolute path, outside the repository";
  }
  if (inside_repository(file.parent_path() / relative) || inside_repository(kRoot / relative)) {
    return "";
  }
  return "'" + name + "' is not a file of the repository";
}

TEST(Citation, FindsCitedNamesOnALine) {
  const std::string line = "// see core/env/RULES" + kExt + " section 4 and README" + kExt +
                           "#layout, or RULES" + kExt + "; not foo" + kExt + "x";
  const std::vector<std::string> expected = {"core/env/RULES" + kExt, "README" + kExt,
                                             "RULES" + kExt};
  EXPECT_EQ(cited_names(line), expected);
}

TEST(Citation, ResolvesAgainstTheCitingFolderAndTheRoot) {
  const fs::path env_file = kRoot / "core" / "env" / "env.h";
  EXPECT_EQ(check_citation("RULES" + kExt, env_file), "");
  EXPECT_EQ(check_citation("core/env/RULES" + kExt, kRoot / "tests" / "x.cpp"), "");
  EXPECT_NE(check_citation("RULES" + kExt, kRoot / "tests" / "x.cpp"), "");
  EXPECT_NE(check_citation("environment" + kExt, env_file), "");
  EXPECT_NE(check_citation("/work/shared/STYLE" + kExt, env_file), "");
}

TEST(Citation, EveryCitedDocumentIsInTheRepository) {
  const std::vector<fs::path> files = files_to_scan();
  ASSERT_GT(files.size(), 100u) << "the source tree was not found at " << kRoot;
  int citations = 0;
  for (const fs::path& file : files) {
    std::ifstream in(file);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      for (const std::string& name : cited_names(line)) {
        ++citations;
        const std::string problem = check_citation(name, file);
        if (!problem.empty()) {
          ADD_FAILURE() << fs::path(file).lexically_relative(kRoot).string() << ":" << number
                        << ": " << problem;
        }
      }
    }
  }
  EXPECT_GT(citations, 50) << "too few citations found: is the scan looking in the right place?";
}

}  // namespace
