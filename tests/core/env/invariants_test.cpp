// Invariants of every step under random and heuristic play, many seeds and fleet sizes:
// positions on the grid, payload and battery bounds, task ownership, max_active, and
// finite observations of the right size (core/env/RULES.md sections 2, 3, 7, 8).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/env/env.h"
#include "tests/core/env/env_test_helpers.h"

namespace uavmarl {
namespace {

// Returns false (after reporting) at the first broken invariant.
bool check_step(const Env& env, const std::vector<Uav>& before, std::span<const float> obs,
                std::span<const float> rewards, int t) {
  const EnvConfig& c = env.config();
  const Scenario& s = env.scenario();
  const int n = env.fleet_size();
  bool ok = true;
  auto fail = [&](const std::string& what) {
    ADD_FAILURE() << "seed " << env.metrics().seed << " N " << n << " t " << t << ": " << what;
    ok = false;
  };
  if (env.step_count() != t) fail("step count");
  for (int i = 0; i < n && ok; ++i) {
    const Uav& u = env.uavs()[i];
    if (u.cell.x < 0 || u.cell.y < 0 || u.cell.x >= s.width() || u.cell.y >= s.height()) {
      fail("UAV " + std::to_string(i) + " off the grid");
    }
    if (manhattan(u.cell, before[i].cell) > 1) fail("UAV jumped");
    if (before[i].grounded && !(u.cell == before[i].cell)) fail("grounded UAV moved");
    if (before[i].grounded && !u.grounded) fail("UAV ungrounded");
    if (u.payload < 0 || u.payload > c.payload_max) fail("payload out of range");
    if (!(u.battery_wh >= 0.0)) fail("negative battery");
    if (u.battery_wh > before[i].battery_wh) fail("battery increased");
    // (a tolerance of a few ulps for the drift of repeated subtraction)
    if (u.battery_wh < c.move_wh - 1e-6 && !u.grounded) fail("cannot pay a move, not grounded");
    if (u.task_id >= 0) {
      const Task* task = env.find_task(u.task_id);
      if (task == nullptr) {
        fail("holds a task that is not active");
      } else if (task->holder != i) {
        fail("held task's holder mismatch");
      }
    }
    for (int j = 0; j < n; ++j) {
      if (env.sighting(i, j).step > t || env.sighting(i, j).step < 0) fail("sighting time");
    }
  }
  const auto tasks = env.active_tasks();
  if (static_cast<int>(tasks.size()) > c.max_active) fail("more than max_active tasks");
  std::vector<int> restocks(s.clinics().size(), 0);
  for (size_t k = 0; k < tasks.size() && ok; ++k) {
    const Task& task = tasks[k];
    if (k > 0 && task.id <= tasks[k - 1].id) fail("tasks not in creation order");
    if (task.holder >= 0) {
      if (task.holder >= n || env.uavs()[task.holder].task_id != task.id) {
        fail("task holder does not hold it");
      }
    } else if (t > task.deadline_step) {
      fail("pending task past its deadline still active");
    }
    if (task.deadline_step != task.created_step + c.deadline(task.urgency)) fail("deadline");
    if (task.source_depot != s.source_depot(task.target_clinic)) fail("source depot");
    if (task.late != (t > task.deadline_step)) fail("late flag");
    if (task.restock && ++restocks[task.target_clinic] > 1) fail("two open restocks");
  }
  for (int clinic = 0; clinic < static_cast<int>(s.clinics().size()); ++clinic) {
    if (!(env.inventory(clinic) >= 0.0)) fail("negative inventory");
  }
  const EpisodeMetrics& m = env.metrics();
  if (m.tasks_created != m.delivered + m.expired + static_cast<int>(tasks.size())) {
    fail("counters do not balance");
  }
  for (float r : rewards) {
    if (!std::isfinite(r)) fail("non-finite reward");
  }
  const size_t size = static_cast<size_t>(n) * env.observation_size();
  for (size_t j = 0; j < size && ok; ++j) {
    if (!std::isfinite(obs[j])) fail("non-finite observation " + std::to_string(j));
  }
  for (size_t j = size; j < obs.size(); ++j) {
    if (obs[j] != 777.0f) fail("observation overran its block");
  }
  return ok;
}

void play(int fleet, int seeds) {
  EnvConfig c;  // Brussels defaults
  c.fleet_size = fleet;
  c.consumption = 0.15;  // restocks during the episode
  Env env(c, Scenario::load(c));
  ASSERT_EQ(env.observation_size(), 27 + 3 * (fleet - 1));
  const size_t size = static_cast<size_t>(fleet) * env.observation_size();
  std::vector<float> obs(size + 4, 777.0f);
  std::vector<float> rewards(fleet);
  std::vector<int8_t> actions(fleet);
  Rng policy(static_cast<uint64_t>(fleet) * 1000);
  for (int seed = 0; seed < seeds; ++seed) {
    env.reset(static_cast<uint64_t>(seed));
    // Some episodes with short batteries, so grounding happens during play.
    if (seed % 5 == 4) {
      for (int i = 0; i < fleet; ++i) env.mutable_uav(i).battery_wh = 0.8 * (20 + 7 * i);
    }
    int t = 0;
    while (!env.done()) {
      if (seed % 2 == 0) {
        envtest::random_policy(policy, actions);
      } else {
        envtest::seek_policy(env, actions);
      }
      const std::vector<Uav> before = env.uavs();
      env.step(actions, rewards);
      env.write_observations({obs.data(), size});
      if (!check_step(env, before, obs, rewards, ++t)) return;
    }
    ASSERT_LE(t, c.max_steps);
  }
}

TEST(Invariants, Fleet1) { play(1, 200); }
TEST(Invariants, Fleet4) { play(4, 200); }
TEST(Invariants, Fleet8) { play(8, 200); }
TEST(Invariants, Fleet16) { play(16, 200); }

}  // namespace
}  // namespace uavmarl
