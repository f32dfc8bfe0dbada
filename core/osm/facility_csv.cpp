#include "core/osm/facility_csv.h"

#include <cstdio>
#include <cstdlib>

namespace uavmarl::osm {
namespace {

// The CSV reader splits at commas outside double quotes and skips lines that start with
// '#'; facility names never hold a double quote (core/osm/facility_names.h).
std::string csv_name(const std::string& name) {
  if (name.find(',') != std::string::npos || (!name.empty() && name.front() == '#')) {
    return '"' + name + '"';
  }
  return name;
}

const char* role_name(FacilityRole role) {
  switch (role) {
    case FacilityRole::kDepot:
      return "depot";
    case FacilityRole::kClinic:
      return "clinic";
    case FacilityRole::kSpare:
      break;
  }
  return "spare";
}

}  // namespace

std::string format_degrees(double degrees) {
  char text[32];
  std::snprintf(text, sizeof text, "%.7f", degrees);
  return text;
}

double as_written(double degrees) { return std::strtod(format_degrees(degrees).c_str(), nullptr); }

std::string facility_csv(const std::vector<PlacedFacility>& rows,
                         const std::vector<std::string>& comments) {
  std::string csv;
  for (const std::string& line : comments) csv += "# " + line + "\n";
  csv += "name,role,lat,lon\n";
  for (const PlacedFacility& f : rows) {
    if (f.role == FacilityRole::kSpare) {
      csv +=
          "# " + osm_reference(f.source) + " shares its cell with '" + f.shares_cell_with + "'\n";
    }
    csv += csv_name(f.source.name) + "," + role_name(f.role) + "," + format_degrees(f.source.lat) +
           "," + format_degrees(f.source.lon) + "\n";
  }
  return csv;
}

}  // namespace uavmarl::osm
