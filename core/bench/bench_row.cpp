#include "core/bench/bench_row.h"

#include <algorithm>

namespace uavmarl {

void fill_statistics(BenchRow& row, std::vector<double> samples) {
  std::sort(samples.begin(), samples.end());
  row.repeats = static_cast<int>(samples.size());
  if (samples.empty()) return;
  const size_t n = samples.size();
  row.median = n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
  row.min = samples.front();
  row.max = samples.back();
}

}  // namespace uavmarl
