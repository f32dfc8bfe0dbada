#include "core/osm/depot_rule.h"

#include <algorithm>
#include <cctype>
#include <numeric>

#include "core/config/close_matches.h"
#include "core/error.h"

namespace uavmarl::osm {
namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return out;
}

// Names a user may have meant: small typos, and names that contain the word ("Brugmann" for
// "CHU Brugmann"), which edit distance alone misses.
std::vector<std::string> suggestions(const std::string& word,
                                     const std::vector<PlacedFacility>& in_grid) {
  std::vector<std::string> names;
  for (const PlacedFacility& f : in_grid) names.push_back(f.source.name);
  std::vector<std::string> found = config::close_matches(word, names, 3);
  const std::string needle = lower(word);
  for (const std::string& name : names) {
    if (found.size() >= 5) break;
    if (lower(name).find(needle) != std::string::npos &&
        std::find(found.begin(), found.end(), name) == found.end()) {
      found.push_back(name);
    }
  }
  for (std::string& name : found) name = "'" + name + "'";
  return found;
}

const PlacedFacility* find_named(const std::string& name, const std::vector<PlacedFacility>& all) {
  for (const PlacedFacility& f : all) {
    if (f.source.name == name) return &f;
  }
  return nullptr;
}

[[noreturn]] void unknown_depot(const std::string& name, const std::vector<PlacedFacility>& in_grid,
                                const std::vector<PlacedFacility>& outside_grid) {
  if (const PlacedFacility* outside = find_named(name, outside_grid)) {
    throw UsageError("--depot: " + describe(outside->source) + " lies outside the grid, in cell (" +
                     std::to_string(outside->cell.x) + ", " + std::to_string(outside->cell.y) +
                     "); move scenario.center_lat/center_lon or enlarge the grid");
  }
  const std::vector<std::string> close = suggestions(name, in_grid);
  throw UsageError("--depot: no hospital or clinic named '" + name + "' in the grid's box" +
                   (close.empty() ? std::string("; `uavmarl scenario --osm FILE --out CSV` "
                                                "without --depot lists them in CSV")
                                  : "; did you mean " + config::join_alternatives(close) + "?"));
}

}  // namespace

std::vector<size_t> resolve_depot_names(const std::vector<std::string>& names,
                                        const std::vector<PlacedFacility>& in_grid,
                                        const std::vector<PlacedFacility>& outside_grid,
                                        int depots) {
  if (static_cast<int>(names.size()) > depots) {
    throw UsageError("--depot: " + std::to_string(names.size()) +
                     " depots named but scenario.depots is " + std::to_string(depots) +
                     "; pass --depots " + std::to_string(names.size()));
  }
  std::vector<size_t> chosen;
  for (const std::string& name : names) {
    const PlacedFacility* f = find_named(name, in_grid);
    if (f == nullptr) unknown_depot(name, in_grid, outside_grid);
    const auto index = static_cast<size_t>(f - in_grid.data());
    if (std::find(chosen.begin(), chosen.end(), index) != chosen.end()) {
      throw UsageError("--depot: '" + name + "' is given twice");
    }
    chosen.push_back(index);
  }
  return chosen;
}

std::vector<size_t> choose_depots(std::vector<PlacedFacility>& facilities,
                                  const std::vector<size_t>& named, int depots,
                                  const std::string& origin) {
  std::vector<size_t> chosen = named;
  std::vector<size_t> order(facilities.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return larger_first(facilities[a].source, facilities[b].source);
  });
  int hospitals = 0;
  for (const size_t i : order) {
    const PlacedFacility& f = facilities[i];
    if (f.role == FacilityRole::kSpare || f.source.kind != FacilityKind::kHospital) continue;
    if (std::find(named.begin(), named.end(), i) != named.end()) continue;
    ++hospitals;
    if (static_cast<int>(chosen.size()) < depots) chosen.push_back(i);
  }
  if (static_cast<int>(chosen.size()) < depots) {
    throw UsageError(
        origin + ": found " + std::to_string(hospitals) +
        " hospitals with a cell of their own in the grid's box" +
        (named.empty() ? ""
                       : " besides the " + std::to_string(named.size()) + " named with --depot") +
        ", need scenario.depots = " + std::to_string(depots) +
        " depots; name other facilities with --depot NAME, lower --depots, or "
        "move scenario.center_lat/center_lon");
  }
  for (PlacedFacility& f : facilities) {
    if (f.role != FacilityRole::kSpare) f.role = FacilityRole::kClinic;
  }
  for (const size_t i : chosen) facilities[i].role = FacilityRole::kDepot;
  return chosen;
}

}  // namespace uavmarl::osm
