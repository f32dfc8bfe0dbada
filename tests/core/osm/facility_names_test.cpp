// core/osm/facility_tags.h and core/osm/facility_names.h: what is a facility, and its name.
#include <gtest/gtest.h>

#include "core/osm/facility_names.h"
#include "core/osm/facility_tags.h"

namespace uavmarl::osm {
namespace {

TEST(FacilityTags, HospitalsAndClinicsByEitherTagAndNothingElse) {
  EXPECT_EQ(facility_kind("hospital", nullptr), FacilityKind::kHospital);
  EXPECT_EQ(facility_kind(nullptr, "hospital"), FacilityKind::kHospital);
  EXPECT_EQ(facility_kind("clinic", nullptr), FacilityKind::kClinic);
  EXPECT_EQ(facility_kind(nullptr, "clinic"), FacilityKind::kClinic);
  EXPECT_EQ(facility_kind("clinic", "hospital"), FacilityKind::kHospital);
  EXPECT_EQ(facility_kind("school", nullptr), std::nullopt);
  EXPECT_EQ(facility_kind(nullptr, "pharmacy"), std::nullopt);
  EXPECT_EQ(facility_kind("doctors", "doctor"), std::nullopt);
  EXPECT_EQ(facility_kind(nullptr, nullptr), std::nullopt);
}

OsmFacility facility(ObjectType type, int64_t id, const std::string& name,
                     FacilityKind kind = FacilityKind::kClinic) {
  OsmFacility f;
  f.type = type;
  f.id = id;
  f.name = name;
  f.kind = kind;
  return f;
}

TEST(FacilityNames, UnnamedGetTheirKindAndObjectDuplicatesANumber) {
  std::vector<OsmFacility> all = {
      facility(ObjectType::kWay, 7, "Same"),
      facility(ObjectType::kNode, 9, "Same"),
      facility(ObjectType::kNode, 3, ""),
      facility(ObjectType::kRelation, 5, "  ", FacilityKind::kHospital),
      facility(ObjectType::kNode, 4, "Same"),
  };
  assign_names(all);
  // Type then id order: n4, n9, w7 for "Same".
  EXPECT_EQ(all[4].name, "Same");
  EXPECT_EQ(all[1].name, "Same (2)");
  EXPECT_EQ(all[0].name, "Same (3)");
  EXPECT_EQ(all[2].name, "clinic n3");
  EXPECT_EQ(all[3].name, "hospital r5");
}

TEST(FacilityNames, RealNamesWinOverGeneratedOnesAndAreCleaned) {
  std::vector<OsmFacility> all = {
      facility(ObjectType::kNode, 1, ""),
      facility(ObjectType::kNode, 2, "clinic n1"),
      facility(ObjectType::kNode, 3, " Saint \"Luc\"\tClinic\n"),
  };
  assign_names(all);
  EXPECT_EQ(all[1].name, "clinic n1");
  EXPECT_EQ(all[0].name, "clinic n1 (2)");
  EXPECT_EQ(all[2].name, "Saint 'Luc' Clinic");
}

}  // namespace
}  // namespace uavmarl::osm
