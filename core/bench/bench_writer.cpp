#include "core/bench/bench_writer.h"

#include "core/io/table_io.h"

namespace uavmarl {

void write_bench(h5::File& file, const std::vector<BenchRow>& rows) {
  h5::Table table;
  auto& suite = table.add_column<std::string>("suite");
  auto& name = table.add_column<std::string>("name");
  auto& fleet = table.add_column<int32_t>("fleet_size");
  auto& threads = table.add_column<int32_t>("threads");
  auto& repeats = table.add_column<int32_t>("repeats");
  auto& median = table.add_column<double>("median");
  auto& min = table.add_column<double>("min");
  auto& max = table.add_column<double>("max");
  auto& unit = table.add_column<std::string>("unit");
  auto& ratio = table.add_column<double>("ratio");
  for (const BenchRow& r : rows) {
    suite.push_back(r.suite);
    name.push_back(r.name);
    fleet.push_back(r.fleet_size);
    threads.push_back(r.threads);
    repeats.push_back(r.repeats);
    median.push_back(r.median);
    min.push_back(r.min);
    max.push_back(r.max);
    unit.push_back(r.unit);
    ratio.push_back(r.ratio);
  }
  h5::write_table(file, "bench", table);
}

}  // namespace uavmarl
