#include "core/train/train_curve.h"

#include "core/env/reward_rows.h"

#include "core/error.h"

namespace uavmarl {

h5::Schema TrainCurve::schema(const std::vector<std::string>& scalars) {
  using h5::ColumnType;
  h5::Schema schema = {{"iteration", ColumnType::kInt64},
                       {"env_steps", ColumnType::kInt64},
                       {"agent_steps", ColumnType::kInt64},
                       {"wall_s", ColumnType::kFloat64},
                       {"episodes", ColumnType::kInt64}};
  for (const char* name :
       {"episode_return_mean", "episode_return_min", "episode_return_max", "episode_len_mean",
        "success_rate", "mission_time_s_mean", "delivered_mean"}) {
    schema.push_back({name, ColumnType::kFloat64});
  }
  for (const auto row : kRewardRowNames) {
    schema.push_back({"reward_" + std::string(row) + "_mean", ColumnType::kFloat64});
  }
  for (const auto& name : scalars) schema.push_back({name, ColumnType::kFloat64});
  schema.push_back({"samples_per_s", ColumnType::kFloat64});
  return schema;
}

TrainCurve::TrainCurve(h5::Location file, const std::vector<std::string>& scalars)
    : table_(h5::AppendableTable::create(file, "train/curve", schema(scalars))),
      rows_(schema(scalars)) {}

void TrainCurve::restore(const h5::Table& rows) {
  if (rows.schema() != rows_.schema()) {
    throw UsageError("checkpoint: its learning curve has other columns than this algorithm's");
  }
  table_.append(rows);
  rows_ = rows;
}

void TrainCurve::append(const std::vector<h5::Cell>& row) {
  rows_.add_row(row);
  table_.append(row);
}

}  // namespace uavmarl
