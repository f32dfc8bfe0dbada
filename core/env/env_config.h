// Every parameter of the medical-delivery environment (spec: core/env/RULES.md).
// The defaults here are the spec's defaults; the keys that set them from INI files
// and the command line are declared once in env_keys.cpp.
#pragma once

#include <array>
#include <string>

namespace uavmarl {

enum class Urgency : int { kCritical = 0, kUrgent = 1, kStandard = 2 };
inline constexpr int kUrgencyCount = 3;

// reward.shaping: the paper's table literally, or its three distance-based rows replaced by
// a potential-based term (core/env/RULES.md section 5a).
enum class Shaping : int { kTable = 0, kPotential = 1 };

// obs.offsets: the unit of the observation's offsets (core/env/RULES.md section 7). kGrid
// divides dx by the grid width and dy by its height, as every coordinate; kSteps gives
// them in cells, so one move changes an offset by exactly 1.
enum class ObsOffsets : int { kGrid = 0, kSteps = 1 };

struct RewardConfig {
  double delivery = 50.0;             // reward.delivery
  double critical_bonus = 20.0;       // reward.critical_bonus (on time only)
  double urgent_bonus = 10.0;         // reward.urgent_bonus (on time only)
  double early = 5.0;                 // reward.early: x (t_deadline - t) / deadline(u)
  double deadline_violation = -15.0;  // reward.deadline_violation
  double mortality = -20.0;           // reward.mortality (on top of the violation)
  double proximity = 0.2;             // reward.proximity
  int proximity_cells = 10;           // reward.proximity_cells
  double pickup = 5.0;                // reward.pickup
  double priority_claim = 3.0;        // reward.priority_claim (urgent or critical pickup)
  double distance_reduction = 0.3;    // reward.distance_reduction per cell
  double progress = 0.5;              // reward.progress
  double refill = 1.0;                // reward.refill
  double depot_visit = 2.0;           // reward.depot_visit
  double move_cost = -0.001;          // reward.move_cost
  double idle = -0.01;                // reward.idle (stay off a depot)
  Shaping shaping = Shaping::kTable;  // reward.shaping
  double shaping_gamma = 0.99;        // reward.shaping_gamma: the learner's discount
};

struct EnvConfig {
  // World (section 1).
  int grid_width = 30;    // grid.width, cells
  int grid_height = 30;   // grid.height, cells
  double cell_m = 400.0;  // grid.cell_m

  // Scenario: empty file means the built-in Brussels facilities.
  std::string scenario_file;
  double center_lat = 50.8467;  // scenario.center_lat, degrees (Grand-Place)
  double center_lon = 4.3525;   // scenario.center_lon, degrees
  int depots = 2;               // scenario.depots: the first D depot rows are used
  int clinics = 6;              // scenario.clinics: the first H clinic rows are used

  // Fleet and UAVs (section 2).
  int fleet_size = 8;         // fleet.size
  double speed_mps = 50.0;    // uav.speed_mps
  int payload_max = 5;        // uav.payload_max, units
  double battery_wh = 500.0;  // uav.battery_wh
  double move_wh = 0.8;       // uav.move_wh
  double service_wh = 0.8;    // uav.service_wh
  double service_s = 5.0;     // uav.service_s

  // Tasks (section 3). Indexed by Urgency.
  std::array<double, kUrgencyCount> urgency_probability = {0.15, 0.35, 0.50};  // tasks.p_*
  std::array<int, kUrgencyCount> deadline_steps = {5, 10, 20};                 // tasks.deadline_*
  double arrival_rate = 0.2;  // tasks.arrival_rate, per step
  int max_active = 10;        // tasks.max_active

  // Clinics.
  double inventory0 = 10.0;         // clinic.inventory0, units
  double consumption = 0.1;         // clinic.consumption, units per step
  double restock_threshold = 2.0;   // clinic.restock_threshold, units
  double units_per_delivery = 1.0;  // clinic.units_per_delivery
  double restock_units = 5.0;       // clinic.restock_units

  // Communication.
  double comm_range_m = 400.0;  // comm.range_m
  bool comm_relay = false;      // comm.relay

  RewardConfig reward;

  // Episode end (section 6).
  int tasks_to_complete = 15;  // mission.tasks_to_complete
  int max_steps = 200;         // mission.max_steps
  bool wind_down = true;       // mission.wind_down: no pickup once the quota is delivered

  // Observation (section 7).
  int obs_pending_tasks = 1;          // obs.pending_tasks
  bool obs_mission_progress = false;  // obs.mission_progress: (delivered + held) / quota
  bool obs_depot_flag = false;        // obs.depot_flag: a pending task waits at the nearest depot
  ObsOffsets obs_offsets = ObsOffsets::kGrid;  // obs.offsets

  // Step duration dt = cell_m / speed_mps (8 s by default).
  double step_s() const { return cell_m / speed_mps; }
  int deadline(Urgency u) const { return deadline_steps[static_cast<int>(u)]; }
};

}  // namespace uavmarl
