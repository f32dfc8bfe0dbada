#include "core/env/env_keys.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/config/field_binding.h"
#include "core/config/value_text.h"
#include "core/error.h"

namespace uavmarl {
namespace {

using config::KeySpec;
using config::Value;

constexpr double kProbabilitySumTolerance = 1e-9;

// The environment's keys bound to EnvConfig's fields (core/config/field_binding.h): a
// key's default is the field's default in EnvConfig{}, so it is written down only once.
// Keys carry their full names (bound with an empty section).
class EnvBindings : public config::FieldBindings<EnvConfig> {
 public:
  template <typename T, class Codec = config::PlainCodec<T>>
  void bind_reward(KeySpec spec, T RewardConfig::*member, Codec codec = {}) {
    bind_access(
        std::move(spec), [member](auto& env) -> auto& { return env.reward.*member; }, codec);
  }
  template <typename T>
  void bind_urgency(KeySpec spec, std::array<T, kUrgencyCount> EnvConfig::*member,
                    Urgency urgency) {
    const auto index = static_cast<std::size_t>(urgency);
    bind_access(
        std::move(spec), [ member, index ](auto& env) -> auto& { return (env.*member)[index]; });
  }
};

// Declarations without a default: bind_access takes it from EnvConfig.
KeySpec integer(std::string name, std::string unit, std::string help) {
  return config::integer_key(std::move(name), 0, std::move(unit), std::move(help));
}
KeySpec real(std::string name, std::string unit, std::string help) {
  return config::real_key(std::move(name), 0.0, std::move(unit), std::move(help));
}
KeySpec flag(std::string name, std::string help) {
  return config::bool_key(std::move(name), false, std::move(help));
}
KeySpec text(std::string name, std::string help) {
  return config::string_key(std::move(name), "", std::move(help));
}

void add_world_fields(EnvBindings& b) {
  b.bind(integer("grid.width", "cells", "Grid width W, west to east").at_least(1),
         &EnvConfig::grid_width);
  b.bind(integer("grid.height", "cells", "Grid height, south to north").at_least(1),
         &EnvConfig::grid_height);

  b.bind(real("grid.cell_m", "m", "Side of a grid cell").above(0), &EnvConfig::cell_m);
  b.bind(text("scenario.file",
              "Facility table (CSV: name,role,lat,lon); empty = the built-in "
              "Brussels facilities")
             .with_alias("scenario"),
         &EnvConfig::scenario_file);

  b.bind(real("scenario.center_lat", "deg", "Latitude of the grid centre").in_range(-90, 90),
         &EnvConfig::center_lat);

  b.bind(real("scenario.center_lon", "deg", "Longitude of the grid centre").in_range(-180, 180),
         &EnvConfig::center_lon);
  b.bind(
      integer("scenario.depots", "depots", "Depots D: the first D depot rows of the facility table")
          .at_least(1)
          .with_alias("depots"),
      &EnvConfig::depots);
  b.bind(integer("scenario.clinics", "clinics",
                 "Clinics H: the first H clinic rows of the facility table")
             .at_least(1),
         &EnvConfig::clinics);
}

void add_uav_fields(EnvBindings& b) {
  b.bind(integer("fleet.size", "UAVs", "Fleet size N").at_least(1).with_alias("fleet"),
         &EnvConfig::fleet_size);

  b.bind(real("uav.speed_mps", "m/s", "Cruise speed; a step lasts cell_m / speed").above(0),
         &EnvConfig::speed_mps);

  b.bind(integer("uav.payload_max", "units", "Payload capacity of a UAV").at_least(1),
         &EnvConfig::payload_max);
  b.bind(real("uav.battery_wh", "Wh", "Battery energy at the start").at_least(0),
         &EnvConfig::battery_wh);

  b.bind(real("uav.move_wh", "Wh", "Energy of one move").at_least(0), &EnvConfig::move_wh);

  b.bind(real("uav.service_wh", "Wh", "Energy of one pickup or delivery").at_least(0),
         &EnvConfig::service_wh);

  b.bind(real("uav.service_s", "s", "Time added to a step in which any UAV picks up or delivers")
             .at_least(0),
         &EnvConfig::service_s);
}

void add_task_fields(EnvBindings& b) {
  const std::array<const char*, kUrgencyCount> names = {"critical", "urgent", "standard"};
  for (int u = 0; u < kUrgencyCount; ++u) {
    const std::string name = names[static_cast<std::size_t>(u)];

    b.bind_urgency(real("tasks.p_" + name, "",
                        "Probability that a new task is " + name + " (the three sum to 1)")
                       .in_range(0, 1),
                   &EnvConfig::urgency_probability, static_cast<Urgency>(u));
  }
  for (int u = 0; u < kUrgencyCount; ++u) {
    const std::string name = names[static_cast<std::size_t>(u)];

    b.bind_urgency(integer("tasks.deadline_" + name, "steps",
                           "Deadline of a task of class " + name + ", from its creation")
                       .at_least(1),
                   &EnvConfig::deadline_steps, static_cast<Urgency>(u));
  }
  b.bind(
      real("tasks.arrival_rate", "1/step", "Probability lambda that a new task arrives at a step")
          .in_range(0, 1)
          .with_alias("arrival-rate"),
      &EnvConfig::arrival_rate);
  b.bind(integer("tasks.max_active", "tasks",
                 "Most tasks active (pending or carried) at once; arrivals "
                 "beyond are dropped")
             .at_least(1),
         &EnvConfig::max_active);
}

void add_clinic_fields(EnvBindings& b) {
  b.bind(real("clinic.inventory0", "units", "Inventory of a clinic at the start").at_least(0),
         &EnvConfig::inventory0);
  b.bind(real("clinic.consumption", "units/step",
              "Base consumption rho, scaled by 1 + waiting patients / 10")
             .at_least(0),
         &EnvConfig::consumption);
  b.bind(real("clinic.restock_threshold", "units",
              "Inventory below which a clinic raises a restock task")
             .at_least(0),
         &EnvConfig::restock_threshold);
  b.bind(
      real("clinic.units_per_delivery", "units", "Inventory added by delivering a patient's task")
          .at_least(0),
      &EnvConfig::units_per_delivery);

  b.bind(real("clinic.restock_units", "units", "Inventory added by delivering a restock task")
             .at_least(0),
         &EnvConfig::restock_units);

  b.bind(real("comm.range_m", "m", "UAVs closer than this (cell centres) exchange positions")
             .at_least(0),
         &EnvConfig::comm_range_m);
  b.bind(flag("comm.relay", "Spread positions over connected groups of UAVs"),
         &EnvConfig::comm_relay);
}

void add_reward(EnvBindings& b, const char* name, const char* unit, const char* help,
                double RewardConfig::*member) {
  b.bind_reward(real(std::string("reward.") + name, unit, help), member);
}

void add_reward_fields(EnvBindings& b) {
  add_reward(b, "delivery", "", "Delivery, on time or late (to the deliverer)",
             &RewardConfig::delivery);
  add_reward(b, "critical_bonus", "", "Bonus for a critical delivery on time",
             &RewardConfig::critical_bonus);
  add_reward(b, "urgent_bonus", "", "Bonus for an urgent delivery on time",
             &RewardConfig::urgent_bonus);
  add_reward(b, "early", "", "Early delivery, x (t_deadline - t) / deadline(u)",
             &RewardConfig::early);
  add_reward(b, "deadline_violation", "",
             "A task expires pending (split over all UAVs) or goes late (to its holder)",
             &RewardConfig::deadline_violation);
  add_reward(b, "mortality", "", "A critical task expires or goes late (on top)",
             &RewardConfig::mortality);
  add_reward(b, "proximity", "",
             "No task held: x max(0, 1 - d / proximity_cells) to the nearest pending source",
             &RewardConfig::proximity);
  b.bind_reward(
      integer("reward.proximity_cells", "cells", "Distance at which the proximity reward reaches 0")
          .at_least(1),
      &RewardConfig::proximity_cells);
  add_reward(b, "pickup", "", "Pickup", &RewardConfig::pickup);
  add_reward(b, "priority_claim", "", "Pickup of an urgent or critical task (on top)",
             &RewardConfig::priority_claim);
  add_reward(b, "distance_reduction", "1/cell",
             "Per cell of distance gained towards the UAV's target",
             &RewardConfig::distance_reduction);
  add_reward(b, "progress", "", "Moving closer to the held task's clinic", &RewardConfig::progress);
  add_reward(b, "refill", "", "Refill at a depot (payload was below max)", &RewardConfig::refill);
  add_reward(b, "depot_visit", "", "Moving onto a depot with payload <= max / 2",
             &RewardConfig::depot_visit);
  add_reward(b, "move_cost", "", "Each move", &RewardConfig::move_cost);
  add_reward(b, "idle", "", "Each stay off a depot cell", &RewardConfig::idle);
  b.bind_reward(
      config::choice_key("reward.shaping", "", {"table", "potential"},
                         "table: the three distance rows as in the paper's table; potential: "
                         "they are replaced by gamma Phi(s') - Phi(s) (core/env/RULES.md 5a)"),
      &RewardConfig::shaping,
      config::ChoiceCodec<Shaping>{
          {{Shaping::kTable, "table"}, {Shaping::kPotential, "potential"}}});
  b.bind_reward(real("reward.shaping_gamma", "",
                     "gamma of the potential term; the learner's discount "
                     "(training refuses another value)")
                    .in_range(0, 1),
                &RewardConfig::shaping_gamma);
}

void add_episode_fields(EnvBindings& b) {
  b.bind(integer("mission.tasks_to_complete", "tasks",
                 "Deliveries for mission success (with no task held)")
             .at_least(1),
         &EnvConfig::tasks_to_complete);

  b.bind(integer("mission.max_steps", "steps", "Episode time-out (truncation)").at_least(1),
         &EnvConfig::max_steps);
  b.bind(flag("mission.wind_down",
              "Once tasks_to_complete are delivered, take no new task; success "
              "when the held ones are delivered (false: pickups go on)"),
         &EnvConfig::wind_down);
  b.bind(integer("obs.pending_tasks", "tasks",
                 "Nearest pending tasks in each observation (zero-filled)")
             .at_least(1),
         &EnvConfig::obs_pending_tasks);
  b.bind(flag("obs.mission_progress",
              "Append (deliveries done + tasks held) / tasks_to_complete to "
              "each observation"),
         &EnvConfig::obs_mission_progress);
  b.bind(flag("obs.depot_flag",
              "Append 1 when a pending task waits at the nearest depot (the one "
              "the observation's nearest-depot offset points to), else 0"),
         &EnvConfig::obs_depot_flag);
  b.bind(config::choice_key("obs.offsets", "", {"grid", "steps"},
                            "Unit of every dx, dy in the observation: grid divides by the "
                            "grid's width and height; steps gives cells (one move = 1)"),
         &EnvConfig::obs_offsets,
         config::ChoiceCodec<ObsOffsets>{
             {{ObsOffsets::kGrid, "grid"}, {ObsOffsets::kSteps, "steps"}}});
}

const EnvBindings& env_bindings() {
  static const EnvBindings b = [] {
    EnvBindings b;
    add_world_fields(b);
    add_uav_fields(b);
    add_task_fields(b);
    add_clinic_fields(b);
    add_reward_fields(b);
    add_episode_fields(b);
    return b;
  }();
  return b;
}

const KeySpec& spec_named(std::string_view name) {
  static const config::Schema schema = [] {
    config::Schema s;
    env_bindings().declare(s, "", EnvConfig{});
    return s;
  }();
  const KeySpec* spec = schema.find(name);
  if (spec == nullptr) throw std::logic_error("no environment key '" + std::string(name) + "'");
  return *spec;
}

// "tasks.p_critical = 0.25 (command line)" for a key of a cross-key message; the origin
// is known only when the EnvConfig came from a Config.
using DescribeKey = std::function<std::string(std::string_view key)>;

std::string key_equals_value(const EnvConfig& env, std::string_view key) {
  return std::string(key) + " = " +
         config::format_value(env_bindings().value_of(key, env), spec_named(key).type);
}

void check_probability_sum(const EnvConfig& env, const DescribeKey& describe) {
  double sum = 0.0;
  for (double p : env.urgency_probability) sum += p;
  if (std::abs(sum - 1.0) <= kProbabilitySumTolerance) return;
  throw UsageError(
      "tasks.p_critical + tasks.p_urgent + tasks.p_standard must sum to 1 (within 1e-9), got " +
      config::format_real(sum) + ": " + describe("tasks.p_critical") + ", " +
      describe("tasks.p_urgent") + ", " + describe("tasks.p_standard"));
}

void check_facilities_fit_grid(const EnvConfig& env, const DescribeKey& describe) {
  const std::int64_t cells = std::int64_t{env.grid_width} * env.grid_height;
  const std::int64_t facilities = std::int64_t{env.depots} + env.clinics;
  if (facilities <= cells) return;
  throw UsageError("scenario.depots + scenario.clinics (" + std::to_string(facilities) +
                   ") exceed the grid's cells (" + std::to_string(cells) +
                   "), and each facility needs a cell of its own: " + describe("scenario.depots") +
                   ", " + describe("scenario.clinics") + ", " + describe("grid.width") + ", " +
                   describe("grid.height"));
}

void check_cross_key_rules(const EnvConfig& env, const DescribeKey& describe) {
  check_probability_sum(env, describe);
  check_facilities_fit_grid(env, describe);
}

}  // namespace

void declare_env_keys(config::Schema& schema) { env_bindings().declare(schema, "", EnvConfig{}); }

EnvConfig env_config_from(const config::Config& config) {
  const EnvConfig env = env_bindings().read(config, "");
  check_cross_key_rules(env, [&](std::string_view key) {
    return key_equals_value(env, key) + " (" + config.origin(key) + ")";
  });
  return env;
}

void set_env_keys(config::Config& config, const EnvConfig& env) {
  env_bindings().write(config, "", env, "EnvConfig");
}

void validate_env_config(const EnvConfig& env) {
  env_bindings().for_each_value("", env, [](const KeySpec& spec, const Value& value) {
    const std::string problem = config::value_problem(spec, value);
    if (problem.empty()) return;
    throw UsageError(spec.name + ": '" + config::format_value(value, spec.type) + "' " + problem +
                     " (origin: EnvConfig); allowed: " + config::describe_allowed(spec));
  });
  check_cross_key_rules(env, [&](std::string_view key) { return key_equals_value(env, key); });
}

}  // namespace uavmarl
