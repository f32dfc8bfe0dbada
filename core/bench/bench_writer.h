// /bench (results/README.md): the rows `uavmarl bench` measured, as one table.
#pragma once

#include <vector>

#include "core/bench/bench_row.h"
#include "core/io/file.h"

namespace uavmarl {

void write_bench(h5::File& file, const std::vector<BenchRow>& rows);

}  // namespace uavmarl
