// The HDF5 datatypes core/io writes, chosen once so every file spells them the same way:
// little-endian standard types on disk (readable anywhere, months later), variable-length
// UTF-8 strings, and booleans as the int8 enum {FALSE, TRUE} that h5py itself writes for
// numpy bool, so h5py and pandas read the column back as bool.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>

#include "core/io/handle.h"

namespace uavmarl::h5 {

template <class T>
struct NumericType;

#define UAVMARL_H5_NUMERIC_TYPE(T, NATIVE, STORED, NAME) \
  template <>                                            \
  struct NumericType<T> {                                \
    static hid_t native() { return NATIVE; }             \
    static hid_t stored() { return STORED; }             \
    static constexpr const char* kName = NAME;           \
  };

UAVMARL_H5_NUMERIC_TYPE(std::int8_t, H5T_NATIVE_INT8, H5T_STD_I8LE, "int8")
UAVMARL_H5_NUMERIC_TYPE(std::int16_t, H5T_NATIVE_INT16, H5T_STD_I16LE, "int16")
UAVMARL_H5_NUMERIC_TYPE(std::int32_t, H5T_NATIVE_INT32, H5T_STD_I32LE, "int32")
UAVMARL_H5_NUMERIC_TYPE(std::int64_t, H5T_NATIVE_INT64, H5T_STD_I64LE, "int64")
UAVMARL_H5_NUMERIC_TYPE(std::uint8_t, H5T_NATIVE_UINT8, H5T_STD_U8LE, "uint8")
UAVMARL_H5_NUMERIC_TYPE(std::uint16_t, H5T_NATIVE_UINT16, H5T_STD_U16LE, "uint16")
UAVMARL_H5_NUMERIC_TYPE(std::uint32_t, H5T_NATIVE_UINT32, H5T_STD_U32LE, "uint32")
UAVMARL_H5_NUMERIC_TYPE(std::uint64_t, H5T_NATIVE_UINT64, H5T_STD_U64LE, "uint64")
UAVMARL_H5_NUMERIC_TYPE(float, H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, "float32")
UAVMARL_H5_NUMERIC_TYPE(double, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, "float64")

#undef UAVMARL_H5_NUMERIC_TYPE

template <class T>
concept Numeric = requires {
  NumericType<T>::kName;
};

// Variable-length string in the given character set; in memory, one `char*` per value.
Handle make_string_type(H5T_cset_t cset = H5T_CSET_UTF8);

// The boolean enum over int8; `stored` picks the little-endian base for files.
Handle make_bool_type(bool stored);

// True for an enum with exactly the members FALSE = 0 and TRUE = 1 over a one-byte integer.
bool is_bool_type(hid_t type);

// "int16", "float32", "string", "compound"...: for messages.
std::string type_name(hid_t type);

}  // namespace uavmarl::h5
