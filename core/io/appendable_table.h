// A table that grows a row at a time and is on disk after every row: /train/curve gets a
// row per training iteration (results/README.md), so a run killed at any point leaves every
// finished iteration readable. The dataset is extendible (unlimited, chunked, shuffle +
// gzip) with a fixed schema; a resumed run reopens it and continues (kafka-to-nexus's
// ExtensibleDataset, README.md#layout).
#pragma once

#include <hdf5.h>

#include <string>
#include <string_view>
#include <vector>

#include "core/io/cell.h"
#include "core/io/column.h"
#include "core/io/compound.h"
#include "core/io/dataset.h"
#include "core/io/location.h"
#include "core/io/table.h"

namespace uavmarl::h5 {

class AppendableTable {
 public:
  // Creates an empty dataset NAME (and missing parent groups) under LOC.
  static AppendableTable create(Location loc, std::string_view name, const Schema& schema);
  // Reopens one that create() made, in a file opened read-write; its schema comes from the
  // file, so the caller checks it matches what it will append.
  static AppendableTable open(Location loc, std::string_view name);

  const Schema& schema() const { return schema_; }
  hsize_t rows() const { return rows_; }

  // Each append writes its rows and flushes the file before returning. A row is one value
  // per column in schema order, checked as Table::add_row checks it.
  void append(const std::vector<Cell>& row);
  template <class... Values>
  void append(const Values&... values) {
    append(std::vector<Cell>{to_cell(values)...});
  }
  // All rows of TABLE, whose schema must equal schema().
  void append(const Table& table);

  // Drops the rows from ROWS on (a resumed run discards the iterations after its
  // checkpoint before appending them again).
  void truncate(hsize_t rows);

 private:
  AppendableTable(Dataset dataset, Schema schema, hsize_t rows);

  Dataset dataset_;
  Schema schema_;
  CompoundLayout layout_;
  hsize_t rows_;
  std::string label_;  // "table FILE:/path", for messages
};

}  // namespace uavmarl::h5
