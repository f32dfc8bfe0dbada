// `uavmarl scenario --osm` end to end (core/osm/OSM.md): the test city of
// tests/support/osm_test_city.h as XML and as PBF, the depot rule, broken extracts, the
// round trip through --scenario, and an evaluation on the imported city.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/env/env_config.h"
#include "core/env/scenario.h"
#include "tests/support/osm_test_city.h"
#include "tests/support/programs.h"
#include "tests/support/run_command.h"

namespace uavmarl {
namespace {

using test::run_shell;
using test::run_uavmarl;
using test::ScratchDir;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The rows of a scenario file without its comments: "name,role" per line.
std::vector<std::string> rows_of(const std::string& csv) {
  std::vector<std::string> rows;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line == "name,role,lat,lon") continue;
    const auto second_comma = line.find(',', line.find(',') + 1);
    rows.push_back(line.substr(0, second_comma));
  }
  return rows;
}

class OsmScenario : public ::testing::Test {
 protected:
  void SetUp() override { dir_.write("city.osm", test::osm_test_city_xml()); }
  test::CommandResult import(const std::string& extra = "",
                             const std::string& extract = "city.osm") {
    return run_uavmarl("scenario --osm " + extract + " --out city.csv " + extra, dir_.path());
  }
  ScratchDir dir_;
};

// Depots by footprint, then clinics by footprint (nodes at 0 m2, by name), then the spare.
const std::vector<std::string> kExpectedRows = {
    "Campus Hospital,depot", "Way Hospital,depot", "Long Clinic,clinic",   "clinic w11,clinic",
    "Node Hospital,clinic",  "Same Name,clinic",   "Same Name (2),clinic", "Twin Clinic,clinic",
    "clinic n2,clinic",      "Twin Clinic B,spare"};

TEST_F(OsmScenario, XmlExtractBecomesTheScenarioOfTheRule) {
  const auto r = import();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(rows_of(read_text(dir_.file("city.csv"))), kExpectedRows);
  EXPECT_NE(r.output.find("warning: 'Twin Clinic B' (n8) shares cell (12, 12) with 'Twin Clinic'"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("12 hospitals and clinics, 2 outside the grid's box"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("2 depots, 7 clinics, 1 spares"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("warning: r2 'Broken Relation': a multipolygon without outer member "
                          "ways; left out"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("School"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Pharmacy"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir_.file("city.csv.partial")));
}

TEST_F(OsmScenario, TheFileLoadsWithScenarioIntoTheCellsOfTheCity) {
  ASSERT_EQ(import().exit_code, 0);
  EnvConfig config;
  config.clinics = 7;  // every clinic row
  const auto scenario = Scenario::from_csv(read_text(dir_.file("city.csv")), "city.csv", config);
  ASSERT_EQ(scenario->depots().size(), 2u);
  EXPECT_EQ(scenario->depots()[0].cell, test::kCampusCell);
  EXPECT_EQ(scenario->depots()[1].cell, test::kWayHospitalCell);
  const auto clinic_cell = [&](const std::string& name) {
    for (const auto& f : scenario->clinics()) {
      if (f.name == name) return f.cell;
    }
    ADD_FAILURE() << name;
    return Cell{-1, -1};
  };
  EXPECT_EQ(clinic_cell("Node Hospital"), test::kNodeHospitalCell);
  EXPECT_EQ(clinic_cell("clinic n2"), test::kUnnamedNodeCell);
  EXPECT_EQ(clinic_cell("clinic w11"), test::kUnnamedWayCell);
  EXPECT_EQ(clinic_cell("Twin Clinic"), test::kTwinCell);
  // At its area-weighted centroid; the mean of its vertices lies in the cell to the west.
  EXPECT_EQ(clinic_cell("Long Clinic"), test::kLongClinicCell);

  const auto drawn = run_uavmarl("scenario --scenario city.csv", dir_.path());
  ASSERT_EQ(drawn.exit_code, 0) << drawn.output;
  EXPECT_NE(drawn.output.find("2 depots, 6 clinics"), std::string::npos) << drawn.output;
  EXPECT_NE(drawn.output.find("Campus Hospital (homes of UAVs"), std::string::npos);
  // The import drew the same map it wrote.
  const auto imported = import("--overwrite");
  EXPECT_NE(imported.output.find(drawn.output.substr(drawn.output.find('\n'))), std::string::npos);
}

TEST_F(OsmScenario, ImportIsReproducible) {
  ASSERT_EQ(import().exit_code, 0);
  const std::string first = read_text(dir_.file("city.csv"));
  ASSERT_EQ(import("--overwrite").exit_code, 0);
  EXPECT_EQ(read_text(dir_.file("city.csv")), first);
}

TEST_F(OsmScenario, PbfConvertedByOsmiumGivesTheSameRows) {
  UAVMARL_REQUIRE_TOOLS({"osmium"});
  const std::string osmium = test::program("osmium");
  ASSERT_EQ(
      run_shell("cd '" + dir_.path() + "' && " + osmium + " cat city.osm -o city.osm.pbf 2>&1")
          .exit_code,
      0);
  ASSERT_EQ(import().exit_code, 0);
  const std::string from_xml = read_text(dir_.file("city.csv"));
  const auto r = import("--overwrite", "city.osm.pbf");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string from_pbf = read_text(dir_.file("city.csv"));
  EXPECT_EQ(rows_of(from_pbf), kExpectedRows);
  // Same coordinates too: everything after the header line is identical.
  const auto body = [](const std::string& csv) {
    return csv.substr(csv.find("name,role,lat,lon"));
  };
  EXPECT_EQ(body(from_pbf), body(from_xml));

  // osmium-tool can also write lz4 blocks, which libosmium reads when built with lz4.
  ASSERT_EQ(run_shell("cd '" + dir_.path() + "' && " + osmium +
                      " cat city.osm -o lz4.osm.pbf -f pbf,pbf_compression=lz4 2>&1")
                .exit_code,
            0);
  const auto lz4 = import("--overwrite", "lz4.osm.pbf");
  ASSERT_EQ(lz4.exit_code, 0) << lz4.output;
  EXPECT_EQ(body(read_text(dir_.file("city.csv"))), body(from_xml));
}

TEST_F(OsmScenario, CompressedXmlGivesTheSameRows) {
  UAVMARL_REQUIRE_TOOLS({"gzip", "bzip2"});
  ASSERT_EQ(run_shell("cd '" + dir_.path() + "' && " + test::program("gzip") +
                      " -c city.osm > city.osm.gz && " + test::program("bzip2") +
                      " -c city.osm > city.osm.bz2")
                .exit_code,
            0);
  for (const char* extract : {"city.osm.gz", "city.osm.bz2"}) {
    const auto r = import("--overwrite", extract);
    ASSERT_EQ(r.exit_code, 0) << extract << "\n" << r.output;
    EXPECT_EQ(rows_of(read_text(dir_.file("city.csv"))), kExpectedRows) << extract;
  }
}

TEST_F(OsmScenario, DepotsByNameAndByCount) {
  auto r = import("--depot 'Node Hospital'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto rows = rows_of(read_text(dir_.file("city.csv")));
  EXPECT_EQ(rows[0], "Node Hospital,depot");
  EXPECT_EQ(rows[1], "Campus Hospital,depot");

  r = import("--overwrite --depots 3 --scenario.clinics 5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  rows = rows_of(read_text(dir_.file("city.csv")));
  EXPECT_EQ(std::vector<std::string>(rows.begin(), rows.begin() + 3),
            (std::vector<std::string>{"Campus Hospital,depot", "Way Hospital,depot",
                                      "Node Hospital,depot"}));
}

TEST_F(OsmScenario, BadRequestsExitTwoSayingWhatWasFoundAndLeaveNoFile) {
  const struct {
    std::string args;
    const char* expected;
  } cases[] = {
      {"--depot 'Node Hospitl'", "did you mean 'Node Hospital'"},
      {"--depot 'Far Hospital'", "outside the grid, in cell (40, 3)"},
      {"--depots 4", "found 3 hospitals"},
      {"--scenario.clinics 8", "found 7 clinics"},
  };
  for (const auto& c : cases) {
    const auto r = import(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir_.file("city.csv"))) << c.args;
    EXPECT_FALSE(std::filesystem::exists(dir_.file("city.csv.partial"))) << c.args;
  }
  ASSERT_EQ(import().exit_code, 0);
  const auto again = import();
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find("already exists; pass --overwrite"), std::string::npos);
  const struct {
    const char* args;
    const char* expected;
  } usages[] = {
      {"scenario --osm city.osm", "--out FILE.csv"},
      {"scenario --out x.csv", "go with --osm"},
      {"scenario --depot 'Way Hospital'", "go with --osm"},
      {"scenario --osm city.osm --out x.csv --scenario city.csv", "not both"},
  };
  for (const auto& u : usages) {
    const auto r = run_uavmarl(u.args, dir_.path());
    EXPECT_EQ(r.exit_code, 2) << u.args << "\n" << r.output;
    EXPECT_NE(r.output.find(u.expected), std::string::npos) << u.args << "\n" << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir_.file("x.csv")));
}

TEST_F(OsmScenario, BrokenExtractsExitTwoNamingTheFile) {
  const std::string xml = test::osm_test_city_xml();
  dir_.write("truncated.osm", xml.substr(0, xml.size() / 2));
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 7919 + 13) % 256);
  dir_.write("garbage.osm.pbf", garbage);
  dir_.write("notes.txt", "not an extract");
  const struct {
    const char* file;
    const char* expected;
  } cases[] = {
      {"truncated.osm", "not a readable OSM extract"},
      {"garbage.osm.pbf", "not a readable OSM extract"},
      {"missing.osm.pbf", "does not exist"},
      {"notes.txt", "allowed: .osm"},
  };
  for (const auto& c : cases) {
    const auto r = import("", c.file);
    EXPECT_EQ(r.exit_code, 2) << c.file << "\n" << r.output;
    EXPECT_NE(r.output.find(std::string("'") + c.file + "'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir_.file("city.csv"))) << c.file;
  }
}

TEST_F(OsmScenario, AnUnsortedExtractIsRefusedWithTheFix) {
  // The campus relation moved before the nodes.
  std::string xml = test::osm_test_city_xml();
  const auto relation = xml.find("  <relation");
  const std::string relation_text = xml.substr(relation, xml.find("</relation>") + 12 - relation);
  xml.erase(relation, relation_text.size());
  xml.insert(xml.find("  <node"), relation_text);
  dir_.write("unsorted.osm", xml);
  const auto r = import("", "unsorted.osm");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is not sorted"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("osmium sort"), std::string::npos) << r.output;
}

TEST_F(OsmScenario, GreedyEvaluatesOnTheImportedCity) {
  ASSERT_EQ(import().exit_code, 0);
  const auto r = run_uavmarl(
      "eval --policy greedy --scenario city.csv --episodes 3 --out e.h5 --quiet", dir_.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("success rate"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir_.file("e.h5")));
}

}  // namespace
}  // namespace uavmarl
