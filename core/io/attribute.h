// Attributes make a results file self-describing (results/README.md): the run metadata on `/`,
// grid sizes on /scenario, the summary statistics on /eval/summary. Writing an attribute
// that exists replaces it. Strings are variable-length UTF-8; integers int64; reals float64.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/location.h"

namespace uavmarl::h5 {

void write_string_attr(Location object, std::string_view name, std::string_view value);
void write_int_attr(Location object, std::string_view name, std::int64_t value);
void write_double_attr(Location object, std::string_view name, double value);

// Readers throw RunError naming the object and attribute when it is missing, is not a
// single value, or has the wrong kind (an integer attribute reads as double; not back).
std::string read_string_attr(Location object, std::string_view name);
std::int64_t read_int_attr(Location object, std::string_view name);
double read_double_attr(Location object, std::string_view name);

bool has_attr(Location object, std::string_view name);
// In name order.
std::vector<std::string> list_attrs(Location object);

}  // namespace uavmarl::h5
