#include "core/io/attribute.h"

#include <hdf5.h>

#include "core/io/check.h"
#include "core/io/types.h"

namespace uavmarl::h5 {
namespace {

std::string attr_label(Location object, std::string_view name) {
  return "attribute '" + std::string(name) + "' of " + object_name(object.id());
}

void write_scalar_attr(Location object, std::string_view name, hid_t stored_type, hid_t memory_type,
                       const void* value) {
  const std::string label = attr_label(object, name);
  const std::string name_text(name);
  if (check_tri(H5Aexists(object.id(), name_text.c_str()), "look up " + label)) {
    check(H5Adelete(object.id(), name_text.c_str()), "replace " + label);
  }
  Handle space = adopt(H5Screate(H5S_SCALAR), H5Sclose, "create a dataspace for " + label);
  Handle attr = adopt(H5Acreate2(object.id(), name_text.c_str(), stored_type, space.get(),
                                 H5P_DEFAULT, H5P_DEFAULT),
                      H5Aclose, "create " + label);
  check(H5Awrite(attr.get(), memory_type, value), "write " + label);
}

// An open attribute known to hold exactly one value.
struct OpenedAttr {
  Handle attr;
  Handle type;
  std::string label;
};

OpenedAttr open_scalar_attr(Location object, std::string_view name) {
  OpenedAttr opened{{}, {}, attr_label(object, name)};
  const std::string name_text(name);
  if (!check_tri(H5Aexists(object.id(), name_text.c_str()), "look up " + opened.label)) {
    throw_hdf5_error("read " + opened.label + ": it does not exist");
  }
  opened.attr =
      adopt(H5Aopen(object.id(), name_text.c_str(), H5P_DEFAULT), H5Aclose, "open " + opened.label);
  opened.type = adopt(H5Aget_type(opened.attr.get()), H5Tclose, "get the type of " + opened.label);
  Handle space =
      adopt(H5Aget_space(opened.attr.get()), H5Sclose, "get the dataspace of " + opened.label);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw_hdf5_error("read " + opened.label + ": it holds more than one value");
  }
  return opened;
}

[[noreturn]] void throw_wrong_kind(const OpenedAttr& opened, std::string_view wanted) {
  throw_hdf5_error("read " + opened.label + " as " + std::string(wanted) + ": it holds " +
                   type_name(opened.type.get()));
}

std::string read_variable_string(const OpenedAttr& opened) {
  Handle memory = make_string_type(H5Tget_cset(opened.type.get()));
  Handle space = adopt(H5Screate(H5S_SCALAR), H5Sclose, "create a dataspace for " + opened.label);
  char* value = nullptr;
  check(H5Aread(opened.attr.get(), memory.get(), &value), "read " + opened.label);
  std::string result = value != nullptr ? value : "";
  H5Dvlen_reclaim(memory.get(), space.get(), H5P_DEFAULT, &value);
  return result;
}

std::string read_fixed_string(const OpenedAttr& opened) {
  std::string buffer(H5Tget_size(opened.type.get()), '\0');
  check(H5Aread(opened.attr.get(), opened.type.get(), buffer.data()), "read " + opened.label);
  return buffer.substr(0, buffer.find('\0'));
}

}  // namespace

void write_string_attr(Location object, std::string_view name, std::string_view value) {
  Handle type = make_string_type();
  const std::string text(value);
  const char* pointer = text.c_str();
  write_scalar_attr(object, name, type.get(), type.get(), &pointer);
}

void write_int_attr(Location object, std::string_view name, std::int64_t value) {
  write_scalar_attr(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void write_double_attr(Location object, std::string_view name, double value) {
  write_scalar_attr(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

std::string read_string_attr(Location object, std::string_view name) {
  const OpenedAttr opened = open_scalar_attr(object, name);
  if (H5Tget_class(opened.type.get()) != H5T_STRING) throw_wrong_kind(opened, "a string");
  const htri_t variable = H5Tis_variable_str(opened.type.get());
  return check_tri(variable, "inspect " + opened.label) ? read_variable_string(opened)
                                                        : read_fixed_string(opened);
}

std::int64_t read_int_attr(Location object, std::string_view name) {
  const OpenedAttr opened = open_scalar_attr(object, name);
  if (H5Tget_class(opened.type.get()) != H5T_INTEGER) throw_wrong_kind(opened, "an integer");
  std::int64_t value = 0;
  check(H5Aread(opened.attr.get(), H5T_NATIVE_INT64, &value), "read " + opened.label);
  return value;
}

double read_double_attr(Location object, std::string_view name) {
  const OpenedAttr opened = open_scalar_attr(object, name);
  const H5T_class_t kind = H5Tget_class(opened.type.get());
  if (kind != H5T_FLOAT && kind != H5T_INTEGER) throw_wrong_kind(opened, "a number");
  double value = 0;
  check(H5Aread(opened.attr.get(), H5T_NATIVE_DOUBLE, &value), "read " + opened.label);
  return value;
}

bool has_attr(Location object, std::string_view name) {
  const std::string name_text(name);
  return check_tri(H5Aexists(object.id(), name_text.c_str()),
                   "look up " + attr_label(object, name));
}

std::vector<std::string> list_attrs(Location object) {
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5A_info_t*, void* out) noexcept -> herr_t {
    try {
      static_cast<std::vector<std::string>*>(out)->emplace_back(name);
      return 0;
    } catch (...) {
      return -1;
    }
  };
  hsize_t index = 0;
  check(H5Aiterate2(object.id(), H5_INDEX_NAME, H5_ITER_INC, &index, collect, &names),
        "list the attributes of " + object_name(object.id()));
  return names;
}

}  // namespace uavmarl::h5
