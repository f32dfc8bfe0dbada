#include "core/io/types.h"

#include <array>
#include <type_traits>

#include "core/io/check.h"
#include "core/io/location.h"

namespace uavmarl::h5 {
namespace {

static_assert(std::is_same_v<hid_t, int64_t>,
              "h5::Location (core/io/location.h) stores identifiers as int64_t, hid_t since "
              "HDF5 1.10");

constexpr std::array<const char*, 2> kBoolNames = {"FALSE", "TRUE"};

std::string integer_name(hid_t type) {
  const bool is_signed = H5Tget_sign(type) == H5T_SGN_2;
  return (is_signed ? "int" : "uint") + std::to_string(8 * H5Tget_size(type));
}

}  // namespace

Handle make_string_type(H5T_cset_t cset) {
  Handle type = adopt(H5Tcopy(H5T_C_S1), H5Tclose, "copy the string datatype");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "make a variable-length string datatype");
  check(H5Tset_cset(type.get(), cset), "set the character set of a string datatype");
  return type;
}

Handle make_bool_type(bool stored) {
  Handle type = adopt(H5Tenum_create(stored ? H5T_STD_I8LE : H5T_NATIVE_INT8), H5Tclose,
                      "create the boolean enum datatype");
  for (std::size_t value = 0; value < kBoolNames.size(); ++value) {
    const auto member = static_cast<std::int8_t>(value);
    check(H5Tenum_insert(type.get(), kBoolNames[value], &member),
          std::string("add ") + kBoolNames[value] + " to the boolean enum datatype");
  }
  return type;
}

bool is_bool_type(hid_t type) {
  if (H5Tget_class(type) != H5T_ENUM || H5Tget_size(type) != 1 || H5Tget_nmembers(type) != 2) {
    return false;
  }
  unsigned found = 0;  // one bit per name in kBoolNames, whichever order they are stored in
  for (unsigned index = 0; index < kBoolNames.size(); ++index) {
    std::int8_t value = -1;
    if (H5Tget_member_value(type, index, &value) < 0) return false;
    char* name = H5Tget_member_name(type, index);
    if (name == nullptr) return false;
    const bool expected = value >= 0 && value < 2 && std::string(name) == kBoolNames[value];
    H5free_memory(name);
    if (!expected) return false;
    found |= 1u << value;
  }
  return found == 0b11;
}

std::string type_name(hid_t type) {
  switch (H5Tget_class(type)) {
    case H5T_INTEGER:
      return integer_name(type);
    case H5T_FLOAT:
      return "float" + std::to_string(8 * H5Tget_size(type));
    case H5T_STRING:
      return "string";
    case H5T_ENUM:
      return is_bool_type(type) ? "bool" : "enum";
    case H5T_COMPOUND:
      return "compound";
    case H5T_ARRAY:
      return "array";
    case H5T_VLEN:
      return "variable-length sequence";
    default:
      return "unsupported type";
  }
}

}  // namespace uavmarl::h5
