#include "core/io/column.h"

#include <array>

namespace uavmarl::h5 {
namespace {

constexpr std::array<std::string_view, std::variant_size_v<ColumnData>> kTypeNames = {
    "int8", "int16", "int32", "int64", "uint8", "float32", "float64", "bool", "string"};

template <std::size_t... kIndices>
ColumnData make_alternative(std::size_t index, std::index_sequence<kIndices...>) {
  static constexpr std::array<ColumnData (*)(), sizeof...(kIndices)> kMakers = {
      [] { return ColumnData(std::in_place_index<kIndices>); }...};
  return kMakers.at(index)();
}

}  // namespace

std::string_view column_type_name(ColumnType type) {
  return kTypeNames.at(static_cast<std::size_t>(type));
}

ColumnData make_column_data(ColumnType type) {
  return make_alternative(static_cast<std::size_t>(type),
                          std::make_index_sequence<std::variant_size_v<ColumnData>>());
}

bool is_valid_column_name(std::string_view name) {
  if (name.empty() || name.front() < 'a' || name.front() > 'z') return false;
  for (const char c : name) {
    const bool allowed = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!allowed) return false;
  }
  return true;
}

}  // namespace uavmarl::h5
