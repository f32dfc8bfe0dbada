#include "core/env/scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/config/text_file.h"
#include "core/embedded.h"
#include "core/env/projection.h"
#include "core/error.h"

namespace uavmarl {
namespace {

// A CSV field or line without surrounding blanks (a CR of a Windows line end included).
std::string trim(std::string_view s) { return std::string(config::trim(s, " \t\r")); }

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      fields.push_back(trim(field));
      field.clear();
    } else {
      field += ch;
    }
  }
  fields.push_back(trim(field));
  return fields;
}

double parse_degrees(const std::string& text, const std::string& where, const char* what,
                     double limit) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value) ||
      std::fabs(value) > limit) {
    throw UsageError(where + ": " + what + " '" + text + "' is not a number of degrees in [-" +
                     std::to_string(static_cast<int>(limit)) + ", " +
                     std::to_string(static_cast<int>(limit)) + "]");
  }
  return value;
}

FacilityRole parse_role(const std::string& text, const std::string& where) {
  if (text == "depot") return FacilityRole::kDepot;
  if (text == "clinic") return FacilityRole::kClinic;
  if (text == "spare") return FacilityRole::kSpare;
  throw UsageError(where + ": role '" + text + "' is not one of depot, clinic, spare");
}

std::vector<Facility> parse_facilities(std::string_view csv_text, const std::string& origin) {
  config::check_text(csv_text, origin);  // a binary file is named, with its line
  std::vector<Facility> facilities;
  std::istringstream in{std::string(csv_text)};
  std::string line;
  int line_number = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string content = trim(line);
    if (content.empty() || content[0] == '#') continue;
    const std::string where = origin + ":" + std::to_string(line_number);
    const auto fields = split_csv_line(content);
    if (!header_seen) {
      header_seen = true;
      if (fields == std::vector<std::string>{"name", "role", "lat", "lon"}) continue;
      throw UsageError(where + ": expected the header 'name,role,lat,lon', got '" + content + "'");
    }
    if (fields.size() != 4) {
      throw UsageError(where + ": expected 4 fields (name,role,lat,lon), got " +
                       std::to_string(fields.size()));
    }
    if (fields[0].empty()) throw UsageError(where + ": empty facility name");
    Facility f;
    f.name = fields[0];
    f.role = parse_role(fields[1], where);
    f.lat = parse_degrees(fields[2], where, "lat", 90.0);
    f.lon = parse_degrees(fields[3], where, "lon", 180.0);
    f.source_line = line_number;
    facilities.push_back(std::move(f));
  }
  if (!header_seen) throw UsageError(origin + ": empty scenario file (no header, no facilities)");
  return facilities;
}

std::vector<Facility> take_role(const std::vector<Facility>& all, FacilityRole role, int count,
                                const std::string& origin, const char* role_name, const char* key) {
  std::vector<Facility> chosen;
  for (const auto& f : all) {
    if (f.role == role && static_cast<int>(chosen.size()) < count) chosen.push_back(f);
  }
  if (static_cast<int>(chosen.size()) < count) {
    throw UsageError(origin + ": " + key + " = " + std::to_string(count) + " but the file has " +
                     std::to_string(chosen.size()) + " " + role_name + " rows");
  }
  return chosen;
}

}  // namespace

Cell project_to_grid(double lat, double lon, const EnvConfig& config) {
  const PlanePoint p = LocalPlane(config.center_lat, config.center_lon).to_plane(lat, lon);
  const double x = std::floor((p.east_m + config.grid_width * config.cell_m / 2.0) / config.cell_m);
  const double y =
      std::floor((p.north_m + config.grid_height * config.cell_m / 2.0) / config.cell_m);
  // Clamp before the cast so a far-away facility stays detectably outside the grid.
  constexpr double kFar = 1e6;
  return Cell{static_cast<int>(std::clamp(x, -kFar, kFar)),
              static_cast<int>(std::clamp(y, -kFar, kFar))};
}

std::shared_ptr<const Scenario> Scenario::load(const EnvConfig& config) {
  if (config.scenario_file.empty()) {
    return from_csv(embedded::kBrusselsFacilitiesCsv, "built-in Brussels scenario", config);
  }
  return from_csv(config::read_text_file(config.scenario_file, "scenario file"),
                  config.scenario_file, config);
}

std::shared_ptr<const Scenario> Scenario::from_csv(std::string_view csv_text,
                                                   const std::string& origin,
                                                   const EnvConfig& config) {
  auto all = parse_facilities(csv_text, origin);
  auto scenario = std::make_shared<Scenario>();
  scenario->width_ = config.grid_width;
  scenario->height_ = config.grid_height;
  scenario->cell_m_ = config.cell_m;
  scenario->origin_ = origin;
  scenario->depots_ =
      take_role(all, FacilityRole::kDepot, config.depots, origin, "depot", "scenario.depots");
  scenario->clinics_ =
      take_role(all, FacilityRole::kClinic, config.clinics, origin, "clinic", "scenario.clinics");

  std::vector<const Facility*> used;
  for (auto* group : {&scenario->depots_, &scenario->clinics_}) {
    for (auto& f : *group) {
      f.cell = project_to_grid(f.lat, f.lon, config);
      if (f.cell.x < 0 || f.cell.y < 0 || f.cell.x >= config.grid_width ||
          f.cell.y >= config.grid_height) {
        throw UsageError(
            origin + ":" + std::to_string(f.source_line) + ": facility '" + f.name + "' at (" +
            std::to_string(f.lat) + ", " + std::to_string(f.lon) + ") falls in cell (" +
            std::to_string(f.cell.x) + ", " + std::to_string(f.cell.y) + "), outside the " +
            std::to_string(config.grid_width) + "x" + std::to_string(config.grid_height) +
            " grid; move scenario.center_lat/center_lon or enlarge the grid");
      }
      for (const Facility* other : used) {
        if (other->cell == f.cell) {
          throw UsageError(origin + ": facilities '" + other->name + "' (line " +
                           std::to_string(other->source_line) + ") and '" + f.name + "' (line " +
                           std::to_string(f.source_line) + ") fall in the same cell (" +
                           std::to_string(f.cell.x) + ", " + std::to_string(f.cell.y) + ")");
        }
      }
      used.push_back(&f);
    }
  }
  scenario->build_lookups();
  return scenario;
}

void Scenario::build_lookups() {
  const int cells = width_ * height_;
  depot_at_.assign(cells, -1);
  clinic_at_.assign(cells, -1);
  nearest_depot_.assign(cells, -1);
  nearest_clinic_.assign(cells, -1);
  for (int d = 0; d < static_cast<int>(depots_.size()); ++d)
    depot_at_[cell_index(depots_[d].cell)] = d;
  for (int c = 0; c < static_cast<int>(clinics_.size()); ++c) {
    clinic_at_[cell_index(clinics_[c].cell)] = c;
  }
  auto nearest = [](const std::vector<Facility>& group, Cell from) {
    int best = -1;
    int best_distance = std::numeric_limits<int>::max();
    for (int i = 0; i < static_cast<int>(group.size()); ++i) {
      const int d = manhattan(from, group[i].cell);
      if (d < best_distance) {  // strict: ties keep the lower index
        best = i;
        best_distance = d;
      }
    }
    return best;
  };
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const Cell c{x, y};
      nearest_depot_[cell_index(c)] = nearest(depots_, c);
      nearest_clinic_[cell_index(c)] = nearest(clinics_, c);
    }
  }
  source_depot_.resize(clinics_.size());
  for (int c = 0; c < static_cast<int>(clinics_.size()); ++c) {
    source_depot_[c] = nearest(depots_, clinics_[c].cell);
  }
}

}  // namespace uavmarl
