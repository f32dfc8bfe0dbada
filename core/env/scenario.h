// Where the depots and clinics are (core/env/RULES.md section 1): read from a CSV of
// `name,role,lat,lon` rows (the built-in Brussels one, or --scenario FILE), projected onto
// the grid with the spec's equirectangular projection, and checked: every facility used
// lies inside the grid and no two share a cell. Also precomputes, per cell, which
// facility stands there and the nearest depot and clinic, so the simulator's hot loop
// looks them up instead of searching.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/env/env_config.h"

namespace uavmarl {

struct Cell {
  int x = 0;
  int y = 0;
  bool operator==(const Cell&) const = default;
};

inline int manhattan(Cell a, Cell b) {
  const int dx = a.x - b.x;
  const int dy = a.y - b.y;
  return (dx < 0 ? -dx : dx) + (dy < 0 ? -dy : dy);
}

enum class FacilityRole { kDepot, kClinic, kSpare };

struct Facility {
  std::string name;
  FacilityRole role = FacilityRole::kSpare;
  double lat = 0.0;
  double lon = 0.0;
  Cell cell;
  int source_line = 0;  // line in the CSV, for messages
};

class Scenario {
 public:
  // Builds from CSV text; `origin` names the file in error messages.
  static std::shared_ptr<const Scenario> from_csv(std::string_view csv_text,
                                                  const std::string& origin,
                                                  const EnvConfig& config);
  // The built-in Brussels facilities or config.scenario_file.
  static std::shared_ptr<const Scenario> load(const EnvConfig& config);

  int width() const { return width_; }
  int height() const { return height_; }
  double cell_m() const { return cell_m_; }
  const std::string& origin() const { return origin_; }
  const std::vector<Facility>& depots() const { return depots_; }
  const std::vector<Facility>& clinics() const { return clinics_; }
  Cell depot_cell(int depot) const { return depots_[depot].cell; }
  Cell clinic_cell(int clinic) const { return clinics_[clinic].cell; }

  int cell_index(Cell c) const { return c.y * width_ + c.x; }
  // Index of the depot at this cell, or -1.
  int depot_at(Cell c) const { return depot_at_[cell_index(c)]; }
  // Index of the clinic at this cell, or -1.
  int clinic_at(Cell c) const { return clinic_at_[cell_index(c)]; }
  // Nearest by Manhattan distance, ties to the lower index.
  int nearest_depot(Cell c) const { return nearest_depot_[cell_index(c)]; }
  int nearest_clinic(Cell c) const { return nearest_clinic_[cell_index(c)]; }
  // The depot that supplies a clinic: the nearest one to it.
  int source_depot(int clinic) const { return source_depot_[clinic]; }

 private:
  void build_lookups();

  int width_ = 0;
  int height_ = 0;
  double cell_m_ = 0.0;
  std::string origin_;
  std::vector<Facility> depots_;
  std::vector<Facility> clinics_;
  std::vector<int> depot_at_;
  std::vector<int> clinic_at_;
  std::vector<int> nearest_depot_;
  std::vector<int> nearest_clinic_;
  std::vector<int> source_depot_;
};

// The projection of core/env/RULES.md section 1, exposed for tests and `uavmarl scenario`.
Cell project_to_grid(double lat, double lon, const EnvConfig& config);

}  // namespace uavmarl
