#include "core/osm/facility_names.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <string>
#include <tuple>

namespace uavmarl::osm {
namespace {

std::string cleaned(const std::string& name) {
  std::string out;
  out.reserve(name.size());
  for (const char ch : name) {
    const auto byte = static_cast<unsigned char>(ch);
    if (byte < 0x20 || byte == 0x7f) {
      out += ' ';
    } else if (ch == '"') {
      out += '\'';
    } else {
      out += ch;
    }
  }
  const auto first = out.find_first_not_of(' ');
  if (first == std::string::npos) return {};
  return out.substr(first, out.find_last_not_of(' ') - first + 1);
}

std::string unique_name(const std::string& name, const std::set<std::string>& taken) {
  if (!taken.count(name)) return name;
  for (int n = 2;; ++n) {
    std::string candidate = name + " (" + std::to_string(n) + ")";
    if (!taken.count(candidate)) return candidate;
  }
}

}  // namespace

void assign_names(std::vector<OsmFacility>& facilities) {
  std::vector<size_t> order(facilities.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return std::tie(facilities[a].type, facilities[a].id) <
           std::tie(facilities[b].type, facilities[b].id);
  });
  // Real names first, so that a generated name never takes one a facility really has.
  std::set<std::string> taken;
  for (const bool generated : {false, true}) {
    for (const size_t i : order) {
      OsmFacility& f = facilities[i];
      std::string name = cleaned(f.name);
      if (name.empty() != generated) continue;
      if (generated) name = std::string(kind_name(f.kind)) + " " + osm_reference(f);
      f.name = unique_name(name, taken);
      taken.insert(f.name);
    }
  }
}

}  // namespace uavmarl::osm
