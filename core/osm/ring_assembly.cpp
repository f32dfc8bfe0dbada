#include "core/osm/ring_assembly.h"

#include <cstddef>

namespace uavmarl::osm {
namespace {

bool closed(const NodeIds& chain) { return chain.size() > 2 && chain.front() == chain.back(); }

// Appends an unused way that starts or ends at the chain's last node; false if none does.
// Members are few (tens), so a linear search is simpler than an index and as fast.
bool extend(NodeIds& chain, const std::vector<NodeIds>& ways, std::vector<bool>& used) {
  const int64_t end = chain.back();
  for (std::size_t w = 0; w < ways.size(); ++w) {
    if (used[w] || ways[w].empty()) continue;
    const NodeIds& way = ways[w];
    if (way.front() == end) {
      chain.insert(chain.end(), way.begin() + 1, way.end());
    } else if (way.back() == end) {
      chain.insert(chain.end(), way.rbegin() + 1, way.rend());
    } else {
      continue;
    }
    used[w] = true;
    return true;
  }
  return false;
}

}  // namespace

std::vector<NodeIds> assemble_rings(const std::vector<NodeIds>& ways) {
  std::vector<NodeIds> rings;
  std::vector<bool> used(ways.size(), false);
  for (std::size_t start = 0; start < ways.size(); ++start) {
    if (used[start] || ways[start].empty()) continue;
    used[start] = true;
    NodeIds chain = ways[start];
    while (!closed(chain) && extend(chain, ways, used)) {
    }
    rings.push_back(std::move(chain));
  }
  return rings;
}

}  // namespace uavmarl::osm
