// core/osm/cell_sharing.h and core/osm/depot_rule.h: one facility per cell, then depots.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/osm/cell_sharing.h"
#include "core/osm/depot_rule.h"

namespace uavmarl::osm {
namespace {

PlacedFacility placed(const std::string& name, FacilityKind kind, double area_m2, Cell cell,
                      int64_t id) {
  PlacedFacility p;
  p.source.type = ObjectType::kWay;
  p.source.id = id;
  p.source.name = name;
  p.source.kind = kind;
  p.source.footprint_m2 = area_m2;
  p.cell = cell;
  return p;
}

constexpr auto kHospital = FacilityKind::kHospital;
constexpr auto kClinic = FacilityKind::kClinic;

std::vector<PlacedFacility> city() {
  return {placed("Small Hospital", kHospital, 100, {1, 1}, 1),
          placed("Big Hospital", kHospital, 9000, {2, 2}, 2),
          placed("Mid Hospital", kHospital, 500, {3, 3}, 3),
          placed("Clinic A", kClinic, 50000, {4, 4}, 4),  // largest, but not a hospital
          placed("Clinic B", kClinic, 0, {5, 5}, 5)};
}

std::vector<std::string> names_of(const std::vector<PlacedFacility>& all,
                                  const std::vector<size_t>& indices) {
  std::vector<std::string> names;
  for (const size_t i : indices) names.push_back(all[i].source.name);
  return names;
}

TEST(DepotRule, TheLargestHospitalsBecomeDepotsTheRestClinics) {
  auto all = city();
  const auto depots = choose_depots(all, {}, 2, "x.osm");
  EXPECT_EQ(names_of(all, depots), (std::vector<std::string>{"Big Hospital", "Mid Hospital"}));
  EXPECT_EQ(all[0].role, FacilityRole::kClinic);
  EXPECT_EQ(all[3].role, FacilityRole::kClinic);
}

TEST(DepotRule, EqualFootprintsGoByName) {
  std::vector<PlacedFacility> all = {placed("Zeta", kHospital, 0, {1, 1}, 1),
                                     placed("Alpha", kHospital, 0, {2, 2}, 9)};
  EXPECT_EQ(names_of(all, choose_depots(all, {}, 1, "x.osm")), (std::vector<std::string>{"Alpha"}));
}

TEST(DepotRule, NamedDepotsComeFirstThenTheLargest) {
  auto all = city();
  const auto named = resolve_depot_names({"Clinic B"}, all, {}, 2);
  const auto depots = choose_depots(all, named, 2, "x.osm");
  EXPECT_EQ(names_of(all, depots), (std::vector<std::string>{"Clinic B", "Big Hospital"}));
}

TEST(DepotRule, TooFewHospitalsSaysHowManyWereFound) {
  auto all = city();
  try {
    choose_depots(all, {}, 4, "x.osm");
    FAIL() << "4 depots from 3 hospitals";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("found 3 hospitals"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scenario.depots = 4"), std::string::npos) << e.what();
  }
}

TEST(DepotRule, BadNamesAreRefusedWithTheirReason) {
  const auto all = city();
  const std::vector<PlacedFacility> outside = {placed("Far Hospital", kHospital, 0, {40, 3}, 7)};
  const struct {
    std::vector<std::string> names;
    const char* expected;
  } cases[] = {
      {{"Big Hospitl"}, "did you mean 'Big Hospital'"},
      {{"Mid"}, "'Mid Hospital'"},
      {{"Far Hospital"}, "outside the grid, in cell (40, 3)"},
      {{"Big Hospital", "Big Hospital"}, "given twice"},
      {{"Big Hospital", "Mid Hospital", "Clinic A"}, "pass --depots 3"},
  };
  for (const auto& c : cases) {
    try {
      resolve_depot_names(c.names, all, outside, 2);
      ADD_FAILURE() << c.expected;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
}

TEST(CellSharing, OneKeepsTheCellTheOthersBecomeSparesWithAWarning) {
  std::vector<PlacedFacility> all = {placed("Clinic Big", kClinic, 9000, {7, 7}, 1),
                                     placed("Hospital Node", kHospital, 0, {7, 7}, 2),
                                     placed("Clinic Small", kClinic, 10, {7, 7}, 3),
                                     placed("Alone", kClinic, 0, {8, 7}, 4)};
  const auto warnings = share_cells(all, std::vector<bool>(all.size(), false));
  EXPECT_EQ(all[1].role, FacilityRole::kClinic) << "a hospital keeps the cell over clinics";
  EXPECT_EQ(all[0].role, FacilityRole::kSpare);
  EXPECT_EQ(all[2].role, FacilityRole::kSpare);
  EXPECT_EQ(all[3].role, FacilityRole::kClinic);
  EXPECT_EQ(all[0].shares_cell_with, "Hospital Node");
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("'Clinic Big' (w1) shares cell (7, 7) with 'Hospital Node'"),
            std::string::npos)
      << warnings[0];
}

TEST(CellSharing, ANamedDepotKeepsItsCellAndTwoNamedInOneCellAreRefused) {
  std::vector<PlacedFacility> all = {placed("Hospital", kHospital, 9000, {7, 7}, 1),
                                     placed("Clinic", kClinic, 0, {7, 7}, 2)};
  share_cells(all, {false, true});
  EXPECT_EQ(all[0].role, FacilityRole::kSpare);
  EXPECT_EQ(all[1].role, FacilityRole::kClinic);
  std::vector<PlacedFacility> again = {placed("Hospital", kHospital, 9000, {7, 7}, 1),
                                       placed("Clinic", kClinic, 0, {7, 7}, 2)};
  EXPECT_THROW(share_cells(again, {true, true}), UsageError);
}

TEST(DepotRule, ASpareIsNeverADepot) {
  std::vector<PlacedFacility> all = {placed("Huge", kHospital, 9e6, {1, 1}, 1),
                                     placed("Bigger", kHospital, 9e7, {1, 1}, 2),
                                     placed("Other", kHospital, 5, {2, 2}, 3)};
  share_cells(all, std::vector<bool>(3, false));
  EXPECT_EQ(names_of(all, choose_depots(all, {}, 2, "x.osm")),
            (std::vector<std::string>{"Bigger", "Other"}));
}

}  // namespace
}  // namespace uavmarl::osm
