// Export and import of an Env's state between steps (checkpoints). What EnvState holds
// and what it leaves out, and why, is listed in env.h.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/env/env.h"

namespace uavmarl {
namespace {

[[noreturn]] void reject(const std::string& what) {
  throw std::invalid_argument("Env::import_state: " + what);
}

void check_size(const char* what, size_t got, size_t wanted) {
  if (got != wanted) {
    reject(std::string(what) + " has " + std::to_string(got) + " entries, expected " +
           std::to_string(wanted));
  }
}

void check_range(const std::string& what, int64_t value, int64_t low, int64_t high) {
  if (value < low || value >= high) {
    reject(what + " = " + std::to_string(value) + " is not in [" + std::to_string(low) + ", " +
           std::to_string(high) + ")");
  }
}

void check_cell(const std::string& what, Cell cell, const Scenario& scenario) {
  check_range(what + ".x", cell.x, 0, scenario.width());
  check_range(what + ".y", cell.y, 0, scenario.height());
}

}  // namespace

// The state is one struct, so exporting is a copy (it allocates: checkpoints only).
EnvState Env::export_state() const { return sim_.state; }

void Env::check_state(const EnvState& state) const {
  // Every index the step uses to address a buffer is checked, so a damaged checkpoint
  // cannot reach memory it should not.
  const auto fleet = static_cast<size_t>(sim_.fleet_size);
  check_size("uavs", state.uavs.size(), fleet);
  check_size("known", state.known.size(), fleet * fleet);
  check_size("inventory", state.inventory.size(), sim_.state.inventory.size());
  check_size("restock_open", state.restock_open.size(), sim_.state.restock_open.size());
  if (state.tasks.size() > static_cast<size_t>(sim_.config.max_active)) {
    reject("tasks has " + std::to_string(state.tasks.size()) + " entries, more than max_active " +
           std::to_string(sim_.config.max_active));
  }
  check_range("step", state.step, 0, int64_t{sim_.config.max_steps} + 1);
  check_range("next_task_id", state.next_task_id, 0, int64_t{1} << 31);
  if (std::all_of(state.rng.state().begin(), state.rng.state().end(),
                  [](uint64_t w) { return w == 0; })) {
    reject("the RNG state is all zeros, which xoshiro256** never reaches");
  }
  for (size_t i = 0; i < fleet; ++i) {
    const std::string name = "uav " + std::to_string(i);
    check_cell(name + " cell", state.uavs[i].cell, *sim_.scenario);
    check_range(name + " task_id", state.uavs[i].task_id, -1, state.next_task_id);
    check_range(name + " last_move", state.uavs[i].last_move, 0, kActionCount);
    check_range(name + " delivered", state.uavs[i].delivered, 0, int64_t{state.next_task_id} + 1);
  }
  for (size_t k = 0; k < state.known.size(); ++k) {
    check_cell("known[" + std::to_string(k) + "] cell", state.known[k].cell, *sim_.scenario);
  }
  int previous_id = -1;
  for (const Task& task : state.tasks) {
    const std::string name = "task " + std::to_string(task.id);
    check_range(name + " id", task.id, previous_id + 1, state.next_task_id);
    previous_id = task.id;
    check_range(name + " source_depot", task.source_depot, 0,
                static_cast<int64_t>(sim_.scenario->depots().size()));
    check_range(name + " target_clinic", task.target_clinic, 0,
                static_cast<int64_t>(sim_.state.inventory.size()));
    check_range(name + " urgency", static_cast<int>(task.urgency), 0, kUrgencyCount);
    check_range(name + " holder", task.holder, -1, sim_.fleet_size);
  }
}

void Env::import_state(const EnvState& state) {
  check_state(state);

  // Member-wise copy: each vector's assignment reuses its storage when it is large enough,
  // so the tasks stay within the capacity of max_active reserved in the constructor.
  sim_.state = state;
  std::fill(sim_.scratch.cell_stamp.begin(), sim_.scratch.cell_stamp.end(), 0);
  std::fill(sim_.scratch.cell_count.begin(), sim_.scratch.cell_count.end(), 0);
  count_pending_by_depot(sim_);
  // A recording Env indexes its log by task id: give it a row per id so far, filled for
  // the active tasks (what earlier tasks did is not part of the state).
  sim_.task_log.clear();
  if (sim_.record_tasks) {
    sim_.task_log.resize(sim_.state.next_task_id);
    for (int id = 0; id < sim_.state.next_task_id; ++id) sim_.task_log[id].id = id;
    for (const Task& task : sim_.state.tasks) {
      sim_.task_log[task.id] =
          TaskRecord{task.id,      task.source_depot, task.target_clinic, task.urgency,
                     task.restock, task.created_step, task.deadline_step, -1,
                     -1,           task.holder};
    }
  }
}

}  // namespace uavmarl
