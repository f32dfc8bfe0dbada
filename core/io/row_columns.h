// A results table declared column by column, each column once: its name in the file, its
// stored type, what it holds (unit included) and how to read its value from one source
// row. The list's order is the file's field order (results/README.md), so a column is
// added, moved or retyped on one line, where before a writer declared every column and
// then filled each in a second place.
//
//   const h5::RowColumns<BenchRow> columns = h5::RowColumns<BenchRow>()
//       .add<int32_t>("threads", "threads the measurement ran on", &BenchRow::threads)
//       .add<double>("median", "median of the repeats, in unit", &BenchRow::median);
//   h5::write_table(file, "bench", columns.table(rows));
#pragma once

#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/io/column.h"
#include "core/io/table.h"

namespace uavmarl::h5 {

template <class Row>
class RowColumns {
 public:
  struct Column {
    std::string name;  // snake_case (is_valid_column_name)
    ColumnType type;
    std::string doc;  // what a value means, with its unit
    std::function<void(ColumnData& values, const Row& row)> append;
  };

  // A column of T whose value for a row is std::invoke(GET, row) converted to T: a member
  // pointer (&Task::id) or a function of the row.
  template <ColumnValue T, class Get>
  RowColumns& add(std::string name, std::string doc, Get get) {
    columns_.push_back(Column{std::move(name), kColumnTypeOf<T>, std::move(doc),
                              [get](ColumnData& values, const Row& row) {
                                std::get<std::vector<T>>(values).push_back(
                                    static_cast<T>(std::invoke(get, row)));
                              }});
    return *this;
  }

  const std::vector<Column>& columns() const { return columns_; }

  // Every column, in order, with one value per element of ROWS.
  Table table(std::span<const Row> rows) const {
    Table table;
    for (const Column& column : columns_) {
      ColumnData& values = table.add_column(column.name, column.type);
      for (const Row& row : rows) column.append(values, row);
    }
    return table;
  }

 private:
  std::vector<Column> columns_;
};

}  // namespace uavmarl::h5
