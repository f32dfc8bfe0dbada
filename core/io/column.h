// The column types a results table may hold, and a table's schema. The set is what the
// result files need (results/README.md) and what pandas reads without surprises: signed
// integers, uint8, float32/64, bool, and variable-length UTF-8 strings.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace uavmarl::h5 {

enum class ColumnType : std::uint8_t {
  kInt8,
  kInt16,
  kInt32,
  kInt64,
  kUInt8,
  kFloat32,
  kFloat64,
  kBool,
  kString,
};

// The values of one column; the alternative's index is its ColumnType.
using ColumnData =
    std::variant<std::vector<std::int8_t>, std::vector<std::int16_t>, std::vector<std::int32_t>,
                 std::vector<std::int64_t>, std::vector<std::uint8_t>, std::vector<float>,
                 std::vector<double>, std::vector<bool>, std::vector<std::string>>;

namespace detail {
template <class T, class Variant>
struct AlternativeIndex;
template <class T, class... Vectors>
struct AlternativeIndex<T, std::variant<Vectors...>> {
  static constexpr std::size_t kIndex = [] {
    constexpr bool kMatches[] = {std::is_same_v<std::vector<T>, Vectors>...};
    for (std::size_t i = 0; i < sizeof...(Vectors); ++i) {
      if (kMatches[i]) return i;
    }
    return sizeof...(Vectors);
  }();
};
}  // namespace detail

template <class T>
concept ColumnValue =
    detail::AlternativeIndex<T, ColumnData>::kIndex < std::variant_size_v<ColumnData>;

template <ColumnValue T>
inline constexpr ColumnType kColumnTypeOf =
    static_cast<ColumnType>(detail::AlternativeIndex<T, ColumnData>::kIndex);

// "int8" ... "float64", "bool", "string".
std::string_view column_type_name(ColumnType type);

// An empty ColumnData holding TYPE's alternative.
ColumnData make_column_data(ColumnType type);

inline ColumnType column_type_of(const ColumnData& data) {
  return static_cast<ColumnType>(data.index());
}

struct ColumnSpec {
  std::string name;
  ColumnType type;
  friend bool operator==(const ColumnSpec&, const ColumnSpec&) = default;
};

using Schema = std::vector<ColumnSpec>;

// Field names are plain snake_case ([a-z][a-z0-9_]*), so every reader can use them as
// identifiers (pandas attribute access, MATLAB struct fields).
bool is_valid_column_name(std::string_view name);

}  // namespace uavmarl::h5
