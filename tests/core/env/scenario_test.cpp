// core/env/RULES.md section 1 (World) and section 2 (homes): the equirectangular projection,
// the built-in Brussels facilities, nearest-depot sourcing, and the scenario CSV checks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/env/env.h"
#include "core/env/scenario.h"
#include "core/error.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

using envtest::cell_centre;
using envtest::expect_usage_error;
using envtest::facility_row;
using envtest::LatLon;

// lat/lon at a given offset in metres from the grid centre (Grand-Place by default).
LatLon offset_m(double east_m, double north_m, const EnvConfig& c = EnvConfig{}) {
  const double lat0 = c.center_lat * std::numbers::pi / 180.0;
  return {c.center_lat + north_m / 110574.0, c.center_lon + east_m / (111320.0 * std::cos(lat0))};
}

TEST(Projection, GridCentreIsTheMiddleCell) {
  const EnvConfig config;
  // east_m = north_m = 0: x = floor((0 + 30 * 400 / 2) / 400) = 15.
  EXPECT_EQ(project_to_grid(config.center_lat, config.center_lon, config), (Cell{15, 15}));
}

TEST(Projection, HandComputedOffsets) {
  const EnvConfig config;
  // 2000 m west, 1000 m north: x = floor((-2000 + 6000) / 400) = 10, y = floor(7000 / 400) = 17.
  LatLon p = offset_m(-2000.0 + 1.0, 1000.0);
  EXPECT_EQ(project_to_grid(p.lat, p.lon, config), (Cell{10, 17}));
  // Just inside the south-west corner is cell (0, 0); x grows east, y grows north.
  p = offset_m(-5999.0, -5999.0);
  EXPECT_EQ(project_to_grid(p.lat, p.lon, config), (Cell{0, 0}));
  p = offset_m(5999.0, 5999.0);
  EXPECT_EQ(project_to_grid(p.lat, p.lon, config), (Cell{29, 29}));
  p = offset_m(5999.0, -5999.0);
  EXPECT_EQ(project_to_grid(p.lat, p.lon, config), (Cell{29, 0}));
  // Just west/south of the grid: negative cells.
  p = offset_m(-6001.0, -6001.0);
  EXPECT_EQ(project_to_grid(p.lat, p.lon, config), (Cell{-1, -1}));
  // 399 m east of the centre is still cell 15; 401 m is cell 16 (floor, cell size 400 m).
  p = offset_m(399.0, 0.0);
  EXPECT_EQ(project_to_grid(p.lat, p.lon, config).x, 15);
  p = offset_m(401.0, 0.0);
  EXPECT_EQ(project_to_grid(p.lat, p.lon, config).x, 16);
}

TEST(Projection, UsesCosOfTheCentreLatitudeAndTheConfiguredGrid) {
  EnvConfig config;
  config.center_lat = 0.0;  // cos(0) = 1: one degree of longitude is 111320 m
  config.center_lon = 0.0;
  config.grid_width = 10;
  config.grid_height = 10;
  config.cell_m = 1000.0;
  // east 2500 m -> x = floor((2500 + 5000) / 1000) = 7; north -4100 m -> y = floor(0.9) = 0.
  EXPECT_EQ(project_to_grid(-4100.0 / 110574.0, 2500.0 / 111320.0, config), (Cell{7, 0}));
}

TEST(Projection, HelperInverseLandsInTheChosenCell) {
  const EnvConfig config;
  for (int x = 0; x < 30; x += 7) {
    for (int y = 0; y < 30; y += 5) {
      const LatLon p = cell_centre({x, y}, config);
      EXPECT_EQ(project_to_grid(p.lat, p.lon, config), (Cell{x, y}));
    }
  }
}

// The built-in Brussels scenario: cells computed by hand from the CSV coordinates with
// east_m = (lon - 4.3525) * 111320 * cos(50.8467 deg), north_m = (lat - 50.8467) * 110574.
TEST(BrusselsScenario, FacilityCellsMatchHandComputedProjection) {
  const EnvConfig config;
  const auto scenario = Scenario::load(config);
  ASSERT_EQ(scenario->depots().size(), 2u);
  ASSERT_EQ(scenario->clinics().size(), 6u);
  EXPECT_EQ(scenario->width(), 30);
  EXPECT_EQ(scenario->height(), 30);
  // UZ Brussel (50.88722, 4.30778): east -3057.2 m, north 4480.5 m -> (7.14, 26.20).
  EXPECT_EQ(scenario->depots()[0].name, "UZ Brussel");
  EXPECT_EQ(scenario->depot_cell(0), (Cell{7, 26}));
  // CHIREC Hopital Delta (50.81611, 4.40000): east 3338.6, north -3382.5 -> (23.35, 6.54).
  EXPECT_EQ(scenario->depots()[1].name, "CHIREC Hopital Delta");
  EXPECT_EQ(scenario->depot_cell(1), (Cell{23, 6}));
  const Cell clinics[6] = {{13, 11},  // CHU Saint-Pierre (13.83, 11.38)
                           {11, 25},  // CHU Brugmann (11.58, 25.82)
                           {16, 17},  // Clinique Saint-Jean (16.42, 17.06)
                           {8, 14},   // Clinique Sainte-Anne Saint-Remi (8.78, 14.70)
                           {19, 9},   // Hopital d'Etterbeek-Ixelles (19.61, 9.06)
                           {17, 3}};  // Cliniques de l'Europe Sainte-Elisabeth (17.83, 3.48)
  for (int c = 0; c < 6; ++c) EXPECT_EQ(scenario->clinic_cell(c), clinics[c]) << "clinic " << c;
  EXPECT_EQ(scenario->clinics()[0].name, "CHU Saint-Pierre");
  EXPECT_EQ(scenario->clinics()[5].name, "Cliniques de l'Europe Sainte-Elisabeth");
}

TEST(BrusselsScenario, SourceDepotIsNearestByManhattanTiesToLowerIndex) {
  const auto scenario = Scenario::load(EnvConfig{});
  // Depots (7,26) and (23,6).
  EXPECT_EQ(scenario->source_depot(0), 1);  // (13,11): 21 vs 15
  EXPECT_EQ(scenario->source_depot(1), 0);  // (11,25): 5 vs 31
  EXPECT_EQ(scenario->source_depot(2), 0);  // (16,17): 18 vs 18, tie -> depot 0
  EXPECT_EQ(scenario->source_depot(3), 0);  // (8,14): 13 vs 23
  EXPECT_EQ(scenario->source_depot(4), 1);  // (19,9): 29 vs 7
  EXPECT_EQ(scenario->source_depot(5), 1);  // (17,3): 33 vs 9
}

TEST(BrusselsScenario, PaperTableUsesTheFirstFourClinicRows) {
  EnvConfig config;
  config.clinics = 4;
  const auto scenario = Scenario::load(config);
  ASSERT_EQ(scenario->clinics().size(), 4u);
  EXPECT_EQ(scenario->clinic_cell(3), (Cell{8, 14}));
}

TEST(BrusselsScenario, UavHomeIsDepotIModD) {
  EnvConfig config;
  config.fleet_size = 5;
  Env env(config, Scenario::load(config));
  env.reset(3);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(env.uavs()[i].cell, env.scenario().depot_cell(i % 2)) << "UAV " << i;
    EXPECT_EQ(env.uavs()[i].payload, 5);
    EXPECT_DOUBLE_EQ(env.uavs()[i].battery_wh, 500.0);
    EXPECT_EQ(env.uavs()[i].task_id, -1);
  }
}

TEST(BrusselsScenario, StepDurationIsCellOverSpeed) { EXPECT_DOUBLE_EQ(EnvConfig{}.step_s(), 8.0); }

std::string header() { return "name,role,lat,lon\n"; }

TEST(ScenarioCsv, FacilityOutsideTheGridIsAnErrorNamingIt) {
  EnvConfig config;
  config.depots = 1;
  config.clinics = 1;
  const std::string csv = header() + facility_row("Home Depot", "depot", offset_m(0, 0)) +
                          facility_row("Far Away Clinic", "clinic", offset_m(0, 7000));
  expect_usage_error([&] { Scenario::from_csv(csv, "far.csv", config); },
                     {"Far Away Clinic", "far.csv"});
  // West of the grid too.
  const std::string west = header() + facility_row("West Depot", "depot", offset_m(-6100, 0)) +
                           facility_row("C", "clinic", offset_m(0, 0));
  expect_usage_error([&] { Scenario::from_csv(west, "west.csv", config); }, {"West Depot"});
}

TEST(ScenarioCsv, TwoFacilitiesInOneCellIsAnErrorNamingBoth) {
  EnvConfig config;
  config.depots = 1;
  config.clinics = 2;
  const std::string csv = header() + facility_row("Alpha Depot", "depot", offset_m(100, 100)) +
                          facility_row("Beta Clinic", "clinic", offset_m(2000, 0)) +
                          facility_row("Gamma Clinic", "clinic", offset_m(150, 300));
  expect_usage_error([&] { Scenario::from_csv(csv, "same.csv", config); },
                     {"Alpha Depot", "Gamma Clinic"});
}

TEST(ScenarioCsv, BinaryFileIsRejected) {
  const EnvConfig config;
  const std::string binary(
      "name,role,lat,lon\n\x7f"
      "ELF\0\0\x01\x02",
      26);
  expect_usage_error([&] { Scenario::from_csv(binary, "blob.bin", config); }, {"blob.bin"});
}

TEST(ScenarioCsv, MalformedRowsNameFileAndLine) {
  EnvConfig config;
  config.depots = 1;
  config.clinics = 1;
  // Wrong field count on line 3 (a comment line counts).
  expect_usage_error(
      [&] {
        Scenario::from_csv("# comment\nname,role,lat,lon\nA,depot,50.85\n", "bad.csv", config);
      },
      {"bad.csv:3"});
  // Latitude that is not a number, line 2.
  expect_usage_error(
      [&] { Scenario::from_csv("name,role,lat,lon\nA,depot,north,4.35\n", "lat.csv", config); },
      {"lat.csv:2", "north"});
  // Unknown role, line 3.
  expect_usage_error(
      [&] {
        Scenario::from_csv("name,role,lat,lon\nA,depot,50.8467,4.3525\nB,hospital,50.85,4.36\n",
                           "role.csv", config);
      },
      {"role.csv:3", "hospital"});
  // Wrong header, line 1.
  expect_usage_error([&] { Scenario::from_csv("facility,kind,y,x\n", "head.csv", config); },
                     {"head.csv:1"});
  // Empty file.
  expect_usage_error([&] { Scenario::from_csv("", "empty.csv", config); }, {"empty.csv"});
}

TEST(ScenarioCsv, TooFewDepotOrClinicRows) {
  EnvConfig config;  // 2 depots, 6 clinics
  const std::string one_depot = header() + facility_row("D", "depot", offset_m(0, 0)) +
                                facility_row("C", "clinic", offset_m(1000, 0));
  expect_usage_error([&] { Scenario::from_csv(one_depot, "few.csv", config); },
                     {"few.csv", "scenario.depots"});
  config.depots = 1;
  expect_usage_error([&] { Scenario::from_csv(one_depot, "few.csv", config); },
                     {"few.csv", "scenario.clinics"});
  config.clinics = 1;
  EXPECT_NO_THROW(Scenario::from_csv(one_depot, "few.csv", config));
}

TEST(ScenarioCsv, UsesTheFirstDRowsOfEachRoleAndIgnoresSpares) {
  EnvConfig config;
  config.depots = 1;
  config.clinics = 1;
  const std::string csv = header() + facility_row("Spare", "spare", offset_m(10, 10)) +
                          facility_row("D0", "depot", offset_m(10, 10 + 400 * 2)) +
                          facility_row("D1", "depot", offset_m(10, 10 + 400 * 3)) +
                          facility_row("C0", "clinic", offset_m(10 + 400 * 4, 10));
  const auto s = Scenario::from_csv(csv, "sub.csv", config);
  ASSERT_EQ(s->depots().size(), 1u);
  EXPECT_EQ(s->depots()[0].name, "D0");
  EXPECT_EQ(s->depot_cell(0), (Cell{15, 17}));
  EXPECT_EQ(s->clinic_cell(0), (Cell{19, 15}));
  EXPECT_EQ(s->depot_at({15, 17}), 0);
  EXPECT_EQ(s->clinic_at({19, 15}), 0);
  EXPECT_EQ(s->depot_at({15, 15}), -1);  // the spare's cell holds no used facility
}

}  // namespace
}  // namespace uavmarl
