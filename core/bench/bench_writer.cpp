#include "core/bench/bench_writer.h"

#include "core/io/row_columns.h"
#include "core/io/table_io.h"

namespace uavmarl {
namespace {

const h5::RowColumns<BenchRow>& bench_columns() {
  static const h5::RowColumns<BenchRow> columns =
      h5::RowColumns<BenchRow>()
          .add<std::string>("suite", "env, nn, train, osm or serve", &BenchRow::suite)
          .add<std::string>("name", "what was measured", &BenchRow::name)
          .add<int32_t>("fleet_size", "UAVs, 0 where none", &BenchRow::fleet_size)
          .add<int32_t>("threads", "threads (bench serve: client connections)", &BenchRow::threads)
          .add<int32_t>("repeats", "measurements the statistics are over", &BenchRow::repeats)
          .add<double>("median", "of the repeats, in unit", &BenchRow::median)
          .add<double>("min", "of the repeats, in unit", &BenchRow::min)
          .add<double>("max", "of the repeats, in unit", &BenchRow::max)
          .add<std::string>("unit", "of median, min and max", &BenchRow::unit)
          .add<double>("ratio", "to the suite's reference figure in the same run, 0 when none",
                       &BenchRow::ratio);
  return columns;
}

}  // namespace

void write_bench(h5::File& file, const std::vector<BenchRow>& rows) {
  h5::write_table(file, "bench", bench_columns().table(rows));
}

}  // namespace uavmarl
