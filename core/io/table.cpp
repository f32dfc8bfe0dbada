#include "core/io/table.h"

#include <stdexcept>

namespace uavmarl::h5 {
namespace {

std::string describe_column(const std::string& name, ColumnType type) {
  return "column '" + name + "' (" + std::string(column_type_name(type)) + ")";
}

[[noreturn]] void throw_wrong_cell(const std::string& name, ColumnType type, const Cell& cell) {
  throw std::invalid_argument(describe_column(name, type) + " cannot hold " +
                              std::string(cell_kind(cell)));
}

// CELL as the element type T of column NAME, or a throw if it does not fit.
template <class T>
T convert_cell(const Cell& cell, const std::string& name) {
  constexpr ColumnType kType = kColumnTypeOf<T>;
  if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>) {
    if (const T* value = std::get_if<T>(&cell)) return *value;
  } else if constexpr (std::is_integral_v<T>) {
    if (const auto* value = std::get_if<std::int64_t>(&cell)) {
      if (std::in_range<T>(*value)) return static_cast<T>(*value);
      throw std::invalid_argument("value " + std::to_string(*value) + " is out of range for " +
                                  describe_column(name, kType));
    }
  } else {
    if (const auto* value = std::get_if<double>(&cell)) return static_cast<T>(*value);
    if (const auto* value = std::get_if<std::int64_t>(&cell)) return static_cast<T>(*value);
  }
  throw_wrong_cell(name, kType, cell);
}

struct CellAppender {
  const Cell& cell;
  const std::string& name;
  bool check_only;

  template <class T>
  void operator()(std::vector<T>& values) const {
    T value = convert_cell<T>(cell, name);
    if (!check_only) values.push_back(std::move(value));
  }
};

}  // namespace

Table::Table(const Schema& schema) {
  for (const ColumnSpec& spec : schema) add_column(spec.name, spec.type);
}

ColumnData& Table::add_column(std::string name, ColumnType type) {
  if (!is_valid_column_name(name)) {
    throw std::invalid_argument("table column name '" + name +
                                "' is not snake_case ([a-z][a-z0-9_]*)");
  }
  if (find_column(name)) throw std::invalid_argument("table column '" + name + "' is repeated");
  columns_.push_back(Column{std::move(name), make_column_data(type)});
  return columns_.back().data;
}

std::size_t Table::typed_index(std::string_view name, ColumnType type) const {
  const std::optional<std::size_t> index = find_column(name);
  if (!index) throw std::invalid_argument("table has no column '" + std::string(name) + "'");
  const Column& column = columns_[*index];
  if (column_type_of(column.data) != type) {
    throw std::invalid_argument(describe_column(column.name, column_type_of(column.data)) +
                                " is not " + std::string(column_type_name(type)));
  }
  return *index;
}

void Table::add_row(const std::vector<Cell>& row) {
  if (row.size() != columns_.size()) {
    throw std::invalid_argument("table row has " + std::to_string(row.size()) + " values for " +
                                std::to_string(columns_.size()) + " columns");
  }
  check_rectangular();
  // Every value is checked before any is added, so a bad one leaves the table as it was.
  for (const bool check_only : {true, false}) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      std::visit(CellAppender{row[i], columns_[i].name, check_only}, columns_[i].data);
    }
  }
}

std::size_t Table::num_rows() const {
  if (columns_.empty()) return 0;
  return std::visit([](const auto& values) { return values.size(); }, columns_.front().data);
}

void Table::check_rectangular() const {
  const std::size_t rows = num_rows();
  for (const Column& column : columns_) {
    const std::size_t length =
        std::visit([](const auto& values) { return values.size(); }, column.data);
    if (length != rows) {
      throw std::invalid_argument("table column '" + column.name + "' has " +
                                  std::to_string(length) + " rows, column '" +
                                  columns_.front().name + "' has " + std::to_string(rows));
    }
  }
}

ColumnType Table::column_type(std::size_t index) const {
  return column_type_of(columns_.at(index).data);
}

std::optional<std::size_t> Table::find_column(std::string_view name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i].name == name) return i;
  }
  return std::nullopt;
}

Schema Table::schema() const {
  Schema schema;
  schema.reserve(columns_.size());
  for (const Column& column : columns_) {
    schema.push_back({column.name, column_type_of(column.data)});
  }
  return schema;
}

}  // namespace uavmarl::h5
