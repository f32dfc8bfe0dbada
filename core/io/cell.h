// One value of a table row before it meets its column: the learning-curve row is built at
// run time from the scalars an algorithm declares, so rows are lists of Cells and each
// Cell is checked against its column's type when it is added (an integer fits any numeric
// column if in range; a real only a float column; bools and strings only their own).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

namespace uavmarl::h5 {

using Cell = std::variant<std::int64_t, double, bool, std::string>;

template <class T>
Cell to_cell(const T& value) {
  if constexpr (std::is_same_v<T, Cell>) {
    return value;
  } else if constexpr (std::is_same_v<T, bool>) {
    return Cell(std::in_place_type<bool>, value);
  } else if constexpr (std::is_integral_v<T>) {
    if (!std::in_range<std::int64_t>(value)) {
      throw std::invalid_argument("table value " + std::to_string(value) + " exceeds int64");
    }
    return Cell(std::in_place_type<std::int64_t>, static_cast<std::int64_t>(value));
  } else if constexpr (std::is_floating_point_v<T>) {
    return Cell(std::in_place_type<double>, static_cast<double>(value));
  } else if constexpr (std::is_convertible_v<const T&, std::string_view>) {
    return Cell(std::in_place_type<std::string>, std::string_view(value));
  } else {
    static_assert(sizeof(T) == 0, "a table value is an integer, a real, a bool or a string");
  }
}

// "an integer", "a real", "a bool", "a string": for messages.
std::string_view cell_kind(const Cell& cell);

}  // namespace uavmarl::h5
