// Step phase 7. UAVs see each other only within
// comm.range_m (cell centres, Euclidean); with comm.relay, what one UAV knows spreads over
// its connected component, so each member ends with the freshest sighting any member had.
#include "core/env/env.h"

namespace uavmarl {
namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

void Env::communicate() {
  const int n = fleet_size_;
  for (int i = 0; i < n; ++i) {
    state_.known[i * n + i] = {state_.uavs[i].cell, state_.step};
    component_[i] = i;
  }
  for (int i = 0; i < n; ++i) {
    const Cell a = state_.uavs[i].cell;
    for (int j = i + 1; j < n; ++j) {
      const Cell b = state_.uavs[j].cell;
      const int dx = a.x - b.x;
      const int dy = a.y - b.y;
      if (dx * dx + dy * dy > comm_range_cells_sq_) continue;
      ++state_.metrics.comm_contacts;
      state_.known[i * n + j] = {b, state_.step};
      state_.known[j * n + i] = {a, state_.step};
      if (config_.comm_relay) component_[find_root(component_, i)] = find_root(component_, j);
    }
  }
  if (config_.comm_relay) relay_knowledge();
}

void Env::relay_knowledge() {
  const int n = fleet_size_;
  for (int i = 0; i < n; ++i) component_[i] = find_root(component_, i);
  for (int k = 0; k < n; ++k) {  // what the component of each member knows of UAV k
    for (int root = 0; root < n; ++root) {
      if (component_[root] != root) continue;
      const Sighting* freshest = nullptr;
      for (int m = 0; m < n; ++m) {
        if (component_[m] != root) continue;
        const Sighting& s = state_.known[m * n + k];
        if (freshest == nullptr || s.step > freshest->step) freshest = &s;
      }
      const Sighting best = *freshest;
      for (int m = 0; m < n; ++m) {
        if (component_[m] == root) state_.known[m * n + k] = best;
      }
    }
  }
}

}  // namespace uavmarl
