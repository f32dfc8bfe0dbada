// /train/curve (results/README.md): a row per training iteration, on disk after every row, and
// the same rows in memory, so every checkpoint can carry the curve up to its iteration
// and a resumed run (whose live file may have been cut by SIGKILL) can write it again.
#pragma once

#include <string>
#include <vector>

#include "core/io/appendable_table.h"
#include "core/io/location.h"
#include "core/io/table.h"

namespace uavmarl {

class TrainCurve {
 public:
  // iteration, env_steps, agent_steps, wall_s, episodes, the episode statistics, the
  // algorithm's SCALARS, samples_per_s.
  static h5::Schema schema(const std::vector<std::string>& scalars);

  // Creates train/curve under FILE.
  TrainCurve(h5::Location file, const std::vector<std::string>& scalars);

  // Appends ROWS (a checkpoint's curve) first; throws UsageError if their columns differ.
  void restore(const h5::Table& rows);
  void append(const std::vector<h5::Cell>& row);
  const h5::Table& rows() const { return rows_; }

 private:
  h5::AppendableTable table_;
  h5::Table rows_;
};

}  // namespace uavmarl
