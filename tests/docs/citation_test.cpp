// Every document the sources cite is in the repository. Code comments, README, experiment
// files, scripts and the figures script cite rule books by name ("core/env/RULES.md section
// 4", "algorithms/README.md", "README.md#layout"); a clone has nothing else to read, so a
// citation of a file that is not in the tree (or of the old spec names, which lived outside
// it) is a broken promise. The test walks the source tree, finds every token ending in the
// markdown extension, and fails naming file:line for each one it cannot resolve, relative
// to the citing file's folder or to the repository root. A citation of a section (`FILE, "Title"`,
// `FILE section 4`, `FILE#anchor`) must name a heading of that file: a title that some
// heading contains (case and backticks aside), a number that opens one ("4." or "5a."), an
// anchor that is a heading's slug. A README cited by name alone, with a section title
// (`README, "Speed"`), is refused: cite it by path, so that the section is checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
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

// The file NAME cited by FILE: relative to FILE's folder, else to the root.
std::optional<fs::path> resolve(const std::string& name, const fs::path& file) {
  std::string relative = name;
  while (relative.rfind("./", 0) == 0) relative.erase(0, 2);
  if (relative.empty() || relative[0] == '/') return std::nullopt;
  if (inside_repository(file.parent_path() / relative)) return file.parent_path() / relative;
  if (inside_repository(kRoot / relative)) return kRoot / relative;
  return std::nullopt;
}

std::string lower_without_backticks(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c != '`') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

// The headings of a markdown file, fenced blocks left out: their text after the #s.
std::vector<std::string> headings(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> found;
  bool fenced = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) fenced = !fenced;
    if (fenced || line.empty() || line[0] != '#') continue;
    const auto text = line.find_first_not_of('#');
    if (text == std::string::npos || line[text] != ' ') continue;
    found.push_back(line.substr(text + 1));
  }
  return found;
}

// GitHub's anchor of a heading: lower case, punctuation dropped, spaces as hyphens.
std::string slug(const std::string& heading) {
  std::string out;
  for (const char c : heading) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '_') {
      out += static_cast<char>(std::tolower(u));
    } else if (c == ' ') {
      out += '-';
    }
  }
  return out;
}

struct SectionCitation {
  std::string name;    // the cited file, "core/env/RULES.md"
  std::string anchor;  // "layout", or empty
  std::string title;   // "Speed", or empty
  std::string number;  // "5a", or empty
};

// The section citations of TEXT (a line, with the next line's text appended so that a title
// wrapped across two comment lines is read whole).
std::vector<SectionCitation> cited_sections(const std::string& text) {
  static const std::regex citation(
      "([A-Za-z0-9_./-]*[A-Za-z0-9_-]\\" + kExt +
      ")(#([A-Za-z0-9_-]+))?(?![A-Za-z0-9_])(?:(?:,| section|,? section)? ?\"([^\"();{}=]+)\"|"
      " section ([0-9]+[a-z]?)\\b| ([0-9]+[a-z]?)\\.? )?");
  std::vector<SectionCitation> found;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), citation);
       it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    SectionCitation one{m[1].str(), m[3].str(), m[4].str(), m[5].str()};
    if (one.number.empty()) one.number = m[6].str();
    if (!one.anchor.empty() || !one.title.empty() || !one.number.empty()) found.push_back(one);
  }
  return found;
}

// Empty when the section CITED names a heading of its file (cited from FILE); else why not.
std::string check_section(const SectionCitation& cited, const fs::path& file) {
  const auto path = resolve(cited.name, file);
  if (!path) return "";  // the file check reports it
  const std::vector<std::string> all = headings(*path);
  const auto any = [&](auto&& matches) { return std::any_of(all.begin(), all.end(), matches); };
  if (!cited.anchor.empty() &&
      !any([&](const std::string& h) { return slug(h) == cited.anchor; })) {
    return "'" + cited.name + "#" + cited.anchor + "': no heading with that anchor";
  }
  if (!cited.title.empty()) {
    const std::string title = lower_without_backticks(cited.title);
    if (!any([&](const std::string& h) {
          return lower_without_backticks(h).find(title) != std::string::npos;
        })) {
      return "'" + cited.name + ", \"" + cited.title + "\"': no such section heading";
    }
  }
  if (!cited.number.empty() &&
      !any([&](const std::string& h) { return h.rfind(cited.number + ".", 0) == 0; })) {
    return "'" + cited.name + " section " + cited.number + "': no such section heading";
  }
  return "";
}

// A README cited by its bare name with a section title: which README is meant?
bool bare_readme_section(const std::string& line) {
  static const std::regex bare("(^|[^A-Za-z0-9_./-])README(, | \\(| section )\"");
  return std::regex_search(line, bare);
}

// The comment text of a line: what follows //, # or * at its start.
std::string comment_text(const std::string& line) {
  const auto start = line.find_first_not_of(" \t/#*");
  return start == std::string::npos ? "" : line.substr(start);
}

TEST(Citation, FindsCitedSections) {
  const auto found = cited_sections("see core/env/RULES" + kExt + " section 4, README" + kExt +
                                    "#layout and cli/README" + kExt + ", \"Conventions\"; RULES" +
                                    kExt + " 5a. and x" + kExt);
  ASSERT_EQ(found.size(), 4u);
  EXPECT_EQ(found[0].number, "4");
  EXPECT_EQ(found[1].anchor, "layout");
  EXPECT_EQ(found[2].title, "Conventions");
  EXPECT_EQ(found[3].number, "5a");
  EXPECT_TRUE(bare_readme_section("(README, \"Speed\")"));
  EXPECT_TRUE(bare_readme_section("the README (\"Why\")"));
  EXPECT_FALSE(bare_readme_section("(README" + kExt + ", \"Speed\")"));
}

TEST(Citation, ChecksThatACitedSectionHeadingExists) {
  const fs::path from = kRoot / "tests" / "x.cpp";
  EXPECT_EQ(check_section({"core/env/RULES" + kExt, "", "", "4"}, from), "");
  EXPECT_EQ(check_section({"core/env/RULES" + kExt, "", "", "5a"}, from), "");
  EXPECT_NE(check_section({"core/env/RULES" + kExt, "", "", "42"}, from), "");
  EXPECT_EQ(check_section({"README" + kExt, "layout", "", ""}, from), "");
  EXPECT_NE(check_section({"README" + kExt, "speed", "", ""}, from), "");
  EXPECT_EQ(check_section({"algorithms/README" + kExt, "", "ppo-large", ""}, from), "");
  EXPECT_NE(check_section({"README" + kExt, "", "Why PPO stalled", ""}, from), "");
  EXPECT_EQ(slug("Cities from `OpenStreetMap`, 2"), "cities-from-openstreetmap-2");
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
  int sections = 0;
  for (const fs::path& file : files) {
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    const std::string where = fs::path(file).lexically_relative(kRoot).string();
    for (size_t i = 0; i < lines.size(); ++i) {
      const std::string& line = lines[i];
      const int number = static_cast<int>(i) + 1;
      const std::string joined =
          line + " " + (i + 1 < lines.size() ? comment_text(lines[i + 1]) : std::string());
      for (const SectionCitation& cited : cited_sections(joined)) {
        if (line.find(cited.name) == std::string::npos) continue;  // the next line's own
        ++sections;
        const std::string problem = check_section(cited, file);
        if (!problem.empty()) ADD_FAILURE() << where << ":" << number << ": " << problem;
      }
      if (file.filename() != "citation_test.cpp" && bare_readme_section(line)) {
        ADD_FAILURE() << where << ":" << number
                      << ": a README cited by name with a section: cite it by path "
                         "(README" +
                             kExt + ", \"Title\" or algorithms/README" + kExt + ", ...)";
      }
      for (const std::string& name : cited_names(line)) {
        ++citations;
        const std::string problem = check_citation(name, file);
        if (!problem.empty()) {
          ADD_FAILURE() << where << ":" << number << ": " << problem;
        }
      }
    }
  }
  EXPECT_GT(citations, 50) << "too few citations found: is the scan looking in the right place?";
  EXPECT_GT(sections, 50) << "too few section citations found";
}

}  // namespace
