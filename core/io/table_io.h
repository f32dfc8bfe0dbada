// Tables on disk: write_table stores a Table as one compound dataset that reads cleanly
// as `pandas.DataFrame(f["eval/episodes"][:])` (results/README.md); the readers serve the tests,
// --resume and the sweep summary, which rebuilds sweep.h5 from the cell files.
#pragma once

#include <hdf5.h>

#include <string>
#include <string_view>
#include <vector>

#include "core/io/location.h"
#include "core/io/table.h"

namespace uavmarl::h5 {

// Creates dataset NAME (and missing parent groups) under LOC holding TABLE, chunked and
// compressed; throws std::invalid_argument for a table without columns or with columns of
// different lengths, RunError if HDF5 fails (NAME exists, disk full...).
void write_table(Location loc, std::string_view name, const Table& table);

// The whole table, every field mapped back to its column type.
Table read_table(Location loc, std::string_view name);

// One field, converted by HDF5 to T: any integer or real field reads as double or int64
// (int64 from a real field truncates, as HDF5 does), a string field as std::string, a
// bool field as bool.
template <ColumnValue T>
std::vector<T> read_column(Location loc, std::string_view table, std::string_view field);

hsize_t table_rows(Location loc, std::string_view table);
std::vector<std::string> table_fields(Location loc, std::string_view table);

}  // namespace uavmarl::h5
