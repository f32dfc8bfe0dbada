// Step phase 7. UAVs see each other only within
// comm.range_m (cell centres, Euclidean); with comm.relay, what one UAV knows spreads over
// its connected component, so each member ends with the freshest sighting any member had.
#include "core/env/phases.h"

namespace uavmarl {
namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

void relay_knowledge(Sim& sim) {
  const int n = sim.fleet_size;
  for (int i = 0; i < n; ++i) sim.scratch.component[i] = find_root(sim.scratch.component, i);
  for (int k = 0; k < n; ++k) {  // what the component of each member knows of UAV k
    for (int root = 0; root < n; ++root) {
      if (sim.scratch.component[root] != root) continue;
      const Sighting* freshest = nullptr;
      for (int m = 0; m < n; ++m) {
        if (sim.scratch.component[m] != root) continue;
        const Sighting& s = sim.state.known[m * n + k];
        if (freshest == nullptr || s.step > freshest->step) freshest = &s;
      }
      const Sighting best = *freshest;
      for (int m = 0; m < n; ++m) {
        if (sim.scratch.component[m] == root) sim.state.known[m * n + k] = best;
      }
    }
  }
}

}  // namespace

void communicate(Sim& sim) {
  const int n = sim.fleet_size;
  for (int i = 0; i < n; ++i) {
    sim.state.known[i * n + i] = {sim.state.uavs[i].cell, sim.state.step};
    sim.scratch.component[i] = i;
  }
  for (int i = 0; i < n; ++i) {
    const Cell a = sim.state.uavs[i].cell;
    for (int j = i + 1; j < n; ++j) {
      const Cell b = sim.state.uavs[j].cell;
      const int dx = a.x - b.x;
      const int dy = a.y - b.y;
      if (dx * dx + dy * dy > sim.comm_range_cells_sq) continue;
      ++sim.state.metrics.comm_contacts;
      sim.state.known[i * n + j] = {b, sim.state.step};
      sim.state.known[j * n + i] = {a, sim.state.step};
      if (sim.config.comm_relay)
        sim.scratch.component[find_root(sim.scratch.component, i)] =
            find_root(sim.scratch.component, j);
    }
  }
  if (sim.config.comm_relay) relay_knowledge(sim);
}

}  // namespace uavmarl
