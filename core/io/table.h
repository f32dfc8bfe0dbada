// A results table held in memory, column by column, before write_table() stores it as one
// compound dataset (results/README.md: /eval/episodes, /scenario/depots, sweep.h5). Fill it by
// rows (add_row) or by columns (the vectors add_column and column return); both stay
// typed. References from add_column/column stay valid as more columns are added.
//
// Misuse (a bad or duplicate name, a value of the wrong kind, the wrong number of
// values) is a programming error and throws std::invalid_argument naming the column.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/cell.h"
#include "core/io/column.h"

namespace uavmarl::h5 {

class Table {
 public:
  Table() = default;
  explicit Table(const Schema& schema);

  ColumnData& add_column(std::string name, ColumnType type);
  template <ColumnValue T>
  std::vector<T>& add_column(std::string name) {
    return std::get<std::vector<T>>(add_column(std::move(name), kColumnTypeOf<T>));
  }

  template <ColumnValue T>
  std::vector<T>& column(std::string_view name) {
    return std::get<std::vector<T>>(columns_[typed_index(name, kColumnTypeOf<T>)].data);
  }
  template <ColumnValue T>
  const std::vector<T>& column(std::string_view name) const {
    return std::get<std::vector<T>>(columns_[typed_index(name, kColumnTypeOf<T>)].data);
  }

  // One value per column, in column order; all are checked before any is added.
  void add_row(const std::vector<Cell>& row);
  template <class... Values>
  void add_row(const Values&... values) {
    add_row(std::vector<Cell>{to_cell(values)...});
  }

  std::size_t num_columns() const { return columns_.size(); }
  // The length of the first column (0 without columns); see check_rectangular().
  std::size_t num_rows() const;
  // Throws unless every column has the same length (write_table calls it).
  void check_rectangular() const;

  const std::string& column_name(std::size_t index) const { return columns_.at(index).name; }
  ColumnType column_type(std::size_t index) const;
  const ColumnData& column_data(std::size_t index) const { return columns_.at(index).data; }
  std::optional<std::size_t> find_column(std::string_view name) const;
  Schema schema() const;

 private:
  struct Column {
    std::string name;
    ColumnData data;
  };

  // The index of column NAME, which must hold TYPE.
  std::size_t typed_index(std::string_view name, ColumnType type) const;

  std::deque<Column> columns_;  // a deque, so adding a column moves no other
};

}  // namespace uavmarl::h5
