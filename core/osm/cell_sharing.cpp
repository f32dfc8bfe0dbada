#include "core/osm/cell_sharing.h"

#include <algorithm>
#include <map>
#include <utility>

#include "core/error.h"

namespace uavmarl::osm {
namespace {

std::string cell_text(Cell c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}

// True when a should keep a cell rather than b.
bool keeps_cell_over(const PlacedFacility& a, bool a_named, const PlacedFacility& b, bool b_named) {
  if (a_named != b_named) return a_named;
  if (a.source.kind != b.source.kind) return a.source.kind == FacilityKind::kHospital;
  return larger_first(a.source, b.source);
}

}  // namespace

std::vector<std::string> share_cells(std::vector<PlacedFacility>& facilities,
                                     const std::vector<bool>& named_depot) {
  std::map<std::pair<int, int>, std::vector<size_t>> by_cell;
  for (size_t i = 0; i < facilities.size(); ++i) {
    by_cell[{facilities[i].cell.x, facilities[i].cell.y}].push_back(i);
  }
  std::vector<std::string> warnings;
  for (auto& [cell, members] : by_cell) {
    if (members.size() < 2) continue;
    std::sort(members.begin(), members.end(), [&](size_t a, size_t b) {
      return keeps_cell_over(facilities[a], named_depot[a], facilities[b], named_depot[b]);
    });
    const PlacedFacility& keeper = facilities[members[0]];
    if (named_depot[members[1]]) {
      throw UsageError("--depot: " + describe(keeper.source) + " and " +
                       describe(facilities[members[1]].source) + " fall in the same cell " +
                       cell_text(keeper.cell) + "; name only one of them");
    }
    for (size_t k = 1; k < members.size(); ++k) {
      PlacedFacility& spare = facilities[members[k]];
      spare.role = FacilityRole::kSpare;
      spare.shares_cell_with = keeper.source.name;
      warnings.push_back(describe(spare.source) + " shares cell " + cell_text(spare.cell) +
                         " with " + describe(keeper.source) + "; written as a spare row");
    }
  }
  return warnings;
}

}  // namespace uavmarl::osm
