// Packs a struct described by a field list (a callable list(s, visit) that calls
// visit(name, field) for every field, as for_each_uav_field does) into one row of an
// int64 table (integers, flags, enums) and one row of a float64 table (reals), and back.
// Unpacking refuses a stored value its field cannot hold, so a damaged checkpoint cannot
// put an out-of-range integer into the simulator.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace uavmarl::checkpoint {

// The column names (comma-separated) and widths of a struct's two rows.
struct FieldColumns {
  std::string counts, reals;
  int count_width = 0, real_width = 0;
};

template <class S, class List>
FieldColumns field_columns(List&& list) {
  const S sample =
      S();  // value-initialised: no aggregate init of members with explicit constructors
  FieldColumns columns;
  list(sample, [&]<class F>(std::string_view name, const F&) {
    const bool real = std::is_floating_point_v<F>;
    std::string& names = real ? columns.reals : columns.counts;
    names += (names.empty() ? "" : ",") + std::string(name);
    ++(real ? columns.real_width : columns.count_width);
  });
  return columns;
}

template <class S, class List>
void pack_fields(const S& s, List&& list, int64_t* counts, double* reals) {
  list(s, [&]<class F>(std::string_view, const F& field) {
    if constexpr (std::is_floating_point_v<F>) {
      *reals++ = static_cast<double>(field);
    } else {
      *counts++ = static_cast<int64_t>(field);
    }
  });
}

// ON_BAD(value) is called (and must throw) for a stored value that does not fit its field.
template <class S, class List, class OnBad>
void unpack_fields(S& s, List&& list, const int64_t* counts, const double* reals, OnBad&& on_bad) {
  list(s, [&]<class F>(std::string_view, F& field) {
    if constexpr (std::is_floating_point_v<F>) {
      field = static_cast<F>(*reals++);
    } else {
      const int64_t value = *counts++;
      if constexpr (std::is_same_v<F, bool>) {
        if (value != 0 && value != 1) on_bad(value);
        field = value == 1;
      } else if constexpr (std::is_enum_v<F>) {
        if (!std::in_range<std::underlying_type_t<F>>(value)) on_bad(value);
        field = static_cast<F>(value);  // the enum's range is checked by its owner
      } else {
        if (!std::in_range<F>(value)) on_bad(value);
        field = static_cast<F>(value);
      }
    }
  });
}

}  // namespace uavmarl::checkpoint
