// A delivery task (core/env/RULES.md section 3): supplies from a source depot to a target
// clinic, with an urgency class and a deadline. Patient tasks come from random arrivals;
// restock tasks come from a clinic whose inventory ran low and have no patient.
#pragma once

#include <cstdint>

#include "core/env/env_config.h"

namespace uavmarl {

struct Task {
  int id = 0;  // sequential within an episode, creation order
  int source_depot = 0;
  int target_clinic = 0;
  Urgency urgency = Urgency::kStandard;
  int created_step = 0;
  int deadline_step = 0;  // t_deadline = t_created + deadline(u)
  int holder = -1;        // UAV index, -1 while pending
  bool late = false;      // held past its deadline (penalised once)
  bool restock = false;   // raised by a clinic, no patient
  bool patient_alive = true;
};

// Task's fields for the checkpoint codec, listed like Uav's (env.h, for_each_uav_field).
template <typename S, typename Visit>
void for_each_task_field(S& t, Visit&& visit) {
  visit("id", t.id);
  visit("source_depot", t.source_depot);
  visit("target_clinic", t.target_clinic);
  visit("urgency", t.urgency);
  visit("created_step", t.created_step);
  visit("deadline_step", t.deadline_step);
  visit("holder", t.holder);
  visit("late", t.late);
  visit("restock", t.restock);
  visit("patient_alive", t.patient_alive);
}

// One row of the task table written with recorded trajectories (results/README.md).
struct TaskRecord {
  int id = 0;
  int source_depot = 0;
  int target_clinic = 0;
  Urgency urgency = Urgency::kStandard;
  bool restock = false;
  int created_step = 0;
  int deadline_step = 0;
  int picked_up_step = -1;
  int delivered_step = -1;
  int holder = -1;
};

}  // namespace uavmarl
