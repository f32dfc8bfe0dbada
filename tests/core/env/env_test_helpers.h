// Shared helpers for the simulator tests (tests/core/env/*_test.cpp): tiny custom
// scenarios whose facilities land in chosen cells (through the inverse of the projection of
// core/env/RULES.md section 1), a world wrapper that steps one Env with explicit actions, and
// two simple policies (uniform random, and a "seek" heuristic that delivers tasks) used for
// random play. Everything here is header-only and deterministic.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "core/env/env.h"
#include "core/env/scenario.h"
#include "core/error.h"
#include "core/random/rng.h"

namespace uavmarl::envtest {

inline constexpr double kMetresPerDegreeLon = 111320.0;  // x cos(lat0)
inline constexpr double kMetresPerDegreeLat = 110574.0;

struct LatLon {
  double lat = 0.0;
  double lon = 0.0;
};

// Inverse of the spec's equirectangular projection: the centre of cell `c`.
inline LatLon cell_centre(Cell c, const EnvConfig& config) {
  const double lat0_rad = config.center_lat * std::numbers::pi / 180.0;
  const double east_m = (c.x + 0.5) * config.cell_m - config.grid_width * config.cell_m / 2.0;
  const double north_m = (c.y + 0.5) * config.cell_m - config.grid_height * config.cell_m / 2.0;
  return {config.center_lat + north_m / kMetresPerDegreeLat,
          config.center_lon + east_m / (kMetresPerDegreeLon * std::cos(lat0_rad))};
}

inline std::string facility_row(const std::string& name, const std::string& role, LatLon p) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, ",%s,%.10f,%.10f\n", role.c_str(), p.lat, p.lon);
  return name + buffer;
}

// A scenario CSV with depots "Depot k" and clinics "Clinic k" at the centres of the cells.
inline std::string scenario_csv(const EnvConfig& config, const std::vector<Cell>& depots,
                                const std::vector<Cell>& clinics) {
  std::string csv = "name,role,lat,lon\n";
  for (size_t k = 0; k < depots.size(); ++k) {
    csv += facility_row("Depot " + std::to_string(k), "depot", cell_centre(depots[k], config));
  }
  for (size_t k = 0; k < clinics.size(); ++k) {
    csv += facility_row("Clinic " + std::to_string(k), "clinic", cell_centre(clinics[k], config));
  }
  return csv;
}

// The standard test layout on the default 30 x 30 grid.
inline constexpr Cell kDepot0{5, 5};
inline constexpr Cell kDepot1{24, 24};
inline constexpr Cell kClinic0{5, 10};   // 5 cells north of depot 0, supplied by it
inline constexpr Cell kClinic1{24, 19};  // 5 cells south of depot 1, supplied by it
inline constexpr Cell kOpen{12, 12};     // a cell with no facility, far from both depots

// A config with no randomness in the world: no arrivals, no consumption (so no restocks),
// and the paper's reward table, whose rows the reward tests check one by one.
inline EnvConfig quiet_config(int fleet = 1) {
  EnvConfig config;
  config.reward.shaping = Shaping::kTable;
  config.fleet_size = fleet;
  config.arrival_rate = 0.0;
  config.consumption = 0.0;
  return config;
}

// One environment on a custom scenario, stepped with explicit actions.
struct World {
  EnvConfig config;
  std::shared_ptr<const Scenario> scenario;
  Env env;
  std::vector<float> rewards;

  static EnvConfig counted(EnvConfig c, const std::vector<Cell>& depots,
                           const std::vector<Cell>& clinics) {
    c.depots = static_cast<int>(depots.size());
    c.clinics = static_cast<int>(clinics.size());
    return c;
  }

  explicit World(const EnvConfig& c, std::vector<Cell> depots = {kDepot0, kDepot1},
                 std::vector<Cell> clinics = {kClinic0, kClinic1}, uint64_t seed = 1)
      : config(counted(c, depots, clinics)),
        scenario(Scenario::from_csv(scenario_csv(config, depots, clinics), "test.csv", config)),
        env(config, scenario),
        rewards(config.fleet_size, 0.0f) {
    env.reset(seed);
  }

  StepResult step(std::initializer_list<int8_t> actions) {
    std::vector<int8_t> a(actions);
    return step(std::span<const int8_t>(a));
  }
  StepResult step(std::span<const int8_t> actions) { return env.step(actions, rewards); }
  StepResult step_all(int8_t action) {
    std::vector<int8_t> a(config.fleet_size, action);
    return step(std::span<const int8_t>(a));
  }

  Uav& uav(int i) { return env.mutable_uav(i); }
  // Puts UAV i on `cell` (its payload and battery unchanged unless given).
  void place(int i, Cell cell, int payload = -1) {
    uav(i).cell = cell;
    if (payload >= 0) uav(i).payload = payload;
  }
  std::vector<float> observation(int i) const {
    std::vector<float> out(env.observation_size(), -99.0f);
    env.write_observation(i, out.data());
    return out;
  }
  const Task* task(int id) const { return env.find_task(id); }
};

// One step along a shortest path, the larger gap first.
inline int8_t toward(Cell from, Cell to) {
  const int dx = to.x - from.x;
  const int dy = to.y - from.y;
  if (dx == 0 && dy == 0) return kStay;
  if (std::abs(dx) >= std::abs(dy)) return dx > 0 ? kEast : kWest;
  return dy > 0 ? kNorth : kSouth;
}

// A simple heuristic that delivers: carry a held task to its clinic, else refill on an
// empty payload, else fetch the nearest pending task, else park at the nearest depot.
inline void seek_policy(const Env& env, std::span<int8_t> actions) {
  const Scenario& s = env.scenario();
  for (int i = 0; i < env.fleet_size(); ++i) {
    const Uav& uav = env.uavs()[i];
    Cell goal = s.depot_cell(s.nearest_depot(uav.cell));
    if (const Task* held = uav.task_id >= 0 ? env.find_task(uav.task_id) : nullptr) {
      goal = s.clinic_cell(held->target_clinic);
    } else if (uav.payload > 0) {
      int best = -1;
      for (const Task& task : env.active_tasks()) {
        if (task.holder >= 0) continue;
        const int d = manhattan(uav.cell, s.depot_cell(task.source_depot));
        if (best < 0 || d < best) {
          best = d;
          goal = s.depot_cell(task.source_depot);
        }
      }
    }
    actions[i] = toward(uav.cell, goal);
  }
}

inline void random_policy(Rng& rng, std::span<int8_t> actions) {
  for (auto& a : actions) a = static_cast<int8_t>(rng.below(kActionCount));
}

// Runs `fn` and checks that it throws UsageError whose message holds every fragment.
template <typename Fn>
void expect_usage_error(Fn&& fn, std::initializer_list<std::string> fragments) {
  try {
    fn();
    ADD_FAILURE() << "expected uavmarl::UsageError";
  } catch (const UsageError& e) {
    const std::string message = e.what();
    for (const auto& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "message '" << message << "' lacks '" << fragment << "'";
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected uavmarl::UsageError, got " << e.what();
  }
}

}  // namespace uavmarl::envtest
