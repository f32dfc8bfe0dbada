#include "core/env/env_keys.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/config/value_text.h"
#include "core/error.h"

namespace uavmarl {
namespace {

using config::Config;
using config::KeyType;
using config::Schema;

Schema env_schema() {
  Schema schema;
  declare_env_keys(schema);
  return schema;
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const UsageError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no UsageError";
  return "";
}

TEST(EnvKeys, DeclaresOneKeyPerFieldOfEnvConfig) {
  // 31 scalar fields, 3 urgency probabilities, 3 deadlines and 18 reward fields in
  // env_config.h, counted by hand: a field added to EnvConfig must be declared too.
  EXPECT_EQ(env_schema().size(), 55u);
  const Schema schema = env_schema();
  for (const char* key : {"grid.width",
                          "grid.height",
                          "grid.cell_m",
                          "scenario.file",
                          "scenario.center_lat",
                          "scenario.center_lon",
                          "scenario.depots",
                          "scenario.clinics",
                          "fleet.size",
                          "uav.speed_mps",
                          "uav.payload_max",
                          "uav.battery_wh",
                          "uav.move_wh",
                          "uav.service_wh",
                          "uav.service_s",
                          "tasks.p_critical",
                          "tasks.p_urgent",
                          "tasks.p_standard",
                          "tasks.deadline_critical",
                          "tasks.deadline_urgent",
                          "tasks.deadline_standard",
                          "tasks.arrival_rate",
                          "tasks.max_active",
                          "clinic.inventory0",
                          "clinic.consumption",
                          "clinic.restock_threshold",
                          "clinic.units_per_delivery",
                          "clinic.restock_units",
                          "comm.range_m",
                          "comm.relay",
                          "reward.delivery",
                          "reward.critical_bonus",
                          "reward.urgent_bonus",
                          "reward.early",
                          "reward.deadline_violation",
                          "reward.mortality",
                          "reward.proximity",
                          "reward.proximity_cells",
                          "reward.pickup",
                          "reward.priority_claim",
                          "reward.distance_reduction",
                          "reward.progress",
                          "reward.refill",
                          "reward.depot_visit",
                          "reward.move_cost",
                          "reward.idle",
                          "reward.shaping",
                          "reward.shaping_gamma",
                          "mission.tasks_to_complete",
                          "mission.max_steps",
                          "mission.wind_down",
                          "obs.pending_tasks",
                          "obs.mission_progress",
                          "obs.depot_flag",
                          "obs.offsets"}) {
    EXPECT_TRUE(schema.contains(key)) << key;
  }
  EXPECT_EQ(schema.find_alias("fleet")->name, "fleet.size");
  EXPECT_EQ(schema.find_alias("arrival-rate")->name, "tasks.arrival_rate");
  EXPECT_EQ(schema.find_alias("scenario")->name, "scenario.file");
  EXPECT_EQ(schema.find("grid.cell_m")->unit, "m");
  EXPECT_EQ(schema.find("uav.speed_mps")->unit, "m/s");
  EXPECT_EQ(schema.find("uav.battery_wh")->unit, "Wh");
  EXPECT_EQ(schema.find("tasks.deadline_urgent")->unit, "steps");
  EXPECT_EQ(schema.find("tasks.arrival_rate")->unit, "1/step");
  EXPECT_EQ(schema.find("comm.relay")->type, KeyType::kBool);
  for (const auto& spec : schema.keys()) EXPECT_FALSE(spec.help.empty()) << spec.name;
}

TEST(EnvKeys, DefaultsAreEnvConfigDefaults) {
  const Config config(env_schema());
  const EnvConfig env = env_config_from(config);
  const EnvConfig expected;
  EXPECT_EQ(env.grid_width, expected.grid_width);
  EXPECT_EQ(env.grid_height, expected.grid_height);
  EXPECT_EQ(env.cell_m, expected.cell_m);
  EXPECT_EQ(env.scenario_file, expected.scenario_file);
  EXPECT_EQ(env.center_lat, expected.center_lat);
  EXPECT_EQ(env.center_lon, expected.center_lon);
  EXPECT_EQ(env.depots, expected.depots);
  EXPECT_EQ(env.clinics, expected.clinics);
  EXPECT_EQ(env.fleet_size, expected.fleet_size);
  EXPECT_EQ(env.payload_max, expected.payload_max);
  EXPECT_EQ(env.battery_wh, expected.battery_wh);
  EXPECT_EQ(env.urgency_probability, expected.urgency_probability);
  EXPECT_EQ(env.deadline_steps, expected.deadline_steps);
  EXPECT_EQ(env.arrival_rate, expected.arrival_rate);
  EXPECT_EQ(env.max_active, expected.max_active);
  EXPECT_EQ(env.consumption, expected.consumption);
  EXPECT_EQ(env.comm_range_m, expected.comm_range_m);
  EXPECT_EQ(env.comm_relay, expected.comm_relay);
  EXPECT_EQ(env.reward.delivery, expected.reward.delivery);
  EXPECT_EQ(env.reward.proximity_cells, expected.reward.proximity_cells);
  EXPECT_EQ(env.reward.move_cost, expected.reward.move_cost);
  EXPECT_EQ(env.reward.idle, expected.reward.idle);
  EXPECT_EQ(env.tasks_to_complete, expected.tasks_to_complete);
  EXPECT_EQ(env.max_steps, expected.max_steps);
  EXPECT_EQ(env.obs_pending_tasks, expected.obs_pending_tasks);
  EXPECT_EQ(env.reward.shaping, Shaping::kTable);
  EXPECT_TRUE(env.wind_down);
  EXPECT_FALSE(env.obs_mission_progress);
  EXPECT_FALSE(env.obs_depot_flag);
  EXPECT_EQ(env.obs_offsets, ObsOffsets::kGrid);
  // And all of them at once: the struct written back is the default Config.
  Config written(env_schema());
  set_env_keys(written, expected);
  EXPECT_EQ(written, config);
  EXPECT_NO_THROW(validate_env_config(expected));
}

// A valid value different from `spec`'s default, for every key.
std::string other_value(const config::KeySpec& spec, int salt) {
  switch (spec.type) {
    case KeyType::kInteger:
      return std::to_string(std::get<std::int64_t>(spec.default_value) + 1 + salt % 3);
    case KeyType::kReal: {
      const double value = std::get<double>(spec.default_value);
      const double other = spec.max_value ? (value + *spec.max_value) / 2 : value + 1 + salt;
      return config::format_real(other);
    }
    case KeyType::kBool:
      return std::get<bool>(spec.default_value) ? "false" : "true";
    case KeyType::kChoice:
      for (const auto& choice : spec.choices) {
        if (choice != std::get<std::string>(spec.default_value)) return choice;
      }
      return spec.choices.front();
    default:
      return "custom_" + std::to_string(salt) + ".csv";
  }
}

TEST(EnvKeys, EveryKeyReachesItsOwnField) {
  const Schema schema = env_schema();
  Config config(schema);
  int salt = 0;
  for (const auto& spec : schema.keys()) {
    config.set(spec.name, other_value(spec, salt++), "test");
  }
  config.set("tasks.p_critical", "0.2", "test");
  config.set("tasks.p_urgent", "0.3", "test");
  config.set("tasks.p_standard", "0.5", "test");
  const EnvConfig env = env_config_from(config);
  EXPECT_EQ(env.fleet_size, config.get_int("fleet.size"));
  EXPECT_EQ(env.deadline(Urgency::kStandard), config.get_int("tasks.deadline_standard"));
  EXPECT_EQ(env.reward.idle, config.get_real("reward.idle"));
  EXPECT_EQ(env.reward.shaping, Shaping::kPotential);
  // If two keys shared a field, one of them would not survive the round trip.
  Config written(schema);
  set_env_keys(written, env);
  EXPECT_EQ(written, config);
}

TEST(EnvKeys, ProbabilitiesMustSumToOne) {
  Config config(env_schema());
  config.set("tasks.p_critical", "0.25", config::kCommandLineOrigin);
  EXPECT_EQ(error_of([&] { env_config_from(config); }),
            "tasks.p_critical + tasks.p_urgent + tasks.p_standard must sum to 1 (within 1e-9), "
            "got 1.1: tasks.p_critical = 0.25 (command line), tasks.p_urgent = 0.35 (default), "
            "tasks.p_standard = 0.5 (default)");
  config.set("tasks.p_standard", "0.4", "x.ini:3");
  EXPECT_NO_THROW(env_config_from(config));
  // Rounding within 1e-9 is fine.
  config.set("tasks.p_standard", "0.4000000001", "x.ini:3");
  EXPECT_NO_THROW(env_config_from(config));
  config.set("tasks.p_standard", "0.40001", "x.ini:3");
  EXPECT_THROW(env_config_from(config), UsageError);
}

TEST(EnvKeys, FacilitiesMustFitTheGrid) {
  Config config(env_schema());
  config.set("grid.width", "2", config::kCommandLineOrigin);
  config.set("grid.height", "3", config::kCommandLineOrigin);
  EXPECT_EQ(error_of([&] { env_config_from(config); }),
            "scenario.depots + scenario.clinics (8) exceed the grid's cells (6), and each "
            "facility needs a cell of its own: scenario.depots = 2 (default), scenario.clinics = "
            "6 (default), grid.width = 2 (command line), grid.height = 3 (command line)");
}

TEST(EnvKeys, PerKeyRangesAreCheckedOnSet) {
  Config config(env_schema());
  EXPECT_EQ(error_of([&] { config.set("tasks.deadline_urgent", "0", "x.ini:9"); }),
            "tasks.deadline_urgent: '0' is out of range (origin: x.ini:9); allowed: integer >= 1");
  EXPECT_EQ(error_of([&] { config.set("grid.width", "0", "command line"); }),
            "grid.width: '0' is out of range (origin: command line); allowed: integer >= 1");
  EXPECT_EQ(error_of([&] { config.set("tasks.arrival_rate", "1.5", "command line"); }),
            "tasks.arrival_rate: '1.5' is out of range (origin: command line); allowed: real in "
            "[0, 1]");
  EXPECT_EQ(error_of([&] { config.set("uav.speed_mps", "0", "command line"); }),
            "uav.speed_mps: '0' is out of range (origin: command line); allowed: real > 0");
}

TEST(EnvKeys, ValidateChecksAnEnvConfigBuiltInCode) {
  EnvConfig env;
  env.deadline_steps[static_cast<int>(Urgency::kCritical)] = 0;
  EXPECT_EQ(error_of([&] { validate_env_config(env); }),
            "tasks.deadline_critical: '0' is out of range (origin: EnvConfig); allowed: integer "
            ">= 1");
  env = EnvConfig{};
  env.grid_height = 0;
  EXPECT_NE(error_of([&] { validate_env_config(env); }).find("grid.height: '0'"),
            std::string::npos);
  env = EnvConfig{};
  env.urgency_probability = {0.5, 0.5, 0.5};
  EXPECT_NE(error_of([&] {
              validate_env_config(env);
            }).find("must sum to 1 (within 1e-9), got 1.5: tasks.p_critical = 0.5, "),
            std::string::npos);
  env = EnvConfig{};
  env.cell_m = std::nan("");
  EXPECT_NE(error_of([&] { validate_env_config(env); }).find("is not a finite number"),
            std::string::npos);
}

}  // namespace
}  // namespace uavmarl
