#include "core/config/presets.h"

#include <gtest/gtest.h>

#include "core/env/env_keys.h"
#include "core/error.h"

namespace uavmarl::config {
namespace {

TEST(Presets, PaperTableSetsTheParameterTableValues) {
  Schema schema;
  declare_env_keys(schema);
  Config config(schema);
  apply_preset(config, "paper-table");
  EXPECT_EQ(config.get_int("scenario.depots"), 2);
  EXPECT_EQ(config.get_int("scenario.clinics"), 4);
  EXPECT_EQ(config.get_int("tasks.deadline_critical"), 10);
  EXPECT_EQ(config.get_int("tasks.deadline_urgent"), 20);
  EXPECT_EQ(config.get_int("tasks.deadline_standard"), 50);
  EXPECT_EQ(config.origin("tasks.deadline_urgent").rfind("preset paper-table:", 0), 0u);
  // Everything else keeps its default.
  EXPECT_TRUE(config.is_default("fleet.size"));
  EXPECT_TRUE(config.is_default("tasks.arrival_rate"));

  const EnvConfig env = env_config_from(config);
  EXPECT_EQ(env.clinics, 4);
  EXPECT_EQ(env.deadline(Urgency::kCritical), 10);
  EXPECT_EQ(env.deadline(Urgency::kUrgent), 20);
  EXPECT_EQ(env.deadline(Urgency::kStandard), 50);
}

TEST(Presets, UnknownPresetListsTheKnownOnes) {
  try {
    find_preset("paper-tabel");
    FAIL() << "no error";
  } catch (const UsageError& error) {
    EXPECT_STREQ(error.what(),
                 "unknown preset 'paper-tabel'; did you mean paper-table?; known presets: "
                 "paper-table, rllib-defaults");
  }
}

}  // namespace
}  // namespace uavmarl::config
