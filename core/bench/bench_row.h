// One measured figure of `uavmarl bench`: the median of repeated runs, with the spread,
// so a reader can tell a real difference from noise.
#pragma once

#include <string>
#include <vector>

namespace uavmarl {

struct BenchRow {
  std::string suite;  // "env", "nn", "train"
  std::string name;   // what was measured
  int fleet_size = 0;
  int threads = 0;
  int repeats = 0;
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::string unit;    // e.g. "agent_steps/s"
  double ratio = 0.0;  // to the suite's reference figure in the same run, 0 when none
};

// Median, min and max of repeated measurements into `row`.
void fill_statistics(BenchRow& row, std::vector<double> samples);

}  // namespace uavmarl
