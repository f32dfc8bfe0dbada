#include "core/io/table_io.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "core/io/check.h"
#include "core/io/compound.h"
#include "core/io/dataset.h"
#include "core/io/layout.h"
#include "core/io/types.h"

namespace uavmarl::h5 {
namespace {

hsize_t rows_of(const Dataset& dataset, std::string_view what) {
  const std::vector<hsize_t> dims = dataset.dims();
  if (dims.size() != 1) {
    throw_hdf5_error("read " + std::string(what) + " as a table: it is not 1-D");
  }
  return dims.front();
}

Handle make_table_layout(hsize_t rows, std::size_t row_bytes, std::string_view what) {
  if (rows == 0) return make_contiguous_layout(what);
  return make_compressed_layout(choose_chunk({rows}, row_bytes, kTableChunkBytes), what);
}

// An open field of a stored table: where read_column gets its values from.
struct Field {
  Dataset dataset;
  Handle type;  // the field's stored member type
  std::string name;
  std::string label;  // "field 'x' of FILE:/table"
  hsize_t rows;
};

Field open_field(Location loc, std::string_view table, std::string_view field) {
  Dataset dataset = open_dataset(loc, table);
  const std::string table_name = object_name(dataset.id());
  Handle type = adopt(H5Dget_type(dataset.id()), H5Tclose, "get the type of " + table_name);
  const std::vector<std::string> names = field_names(type.get(), table_name);
  const auto found = std::find(names.begin(), names.end(), field);
  std::string label = "field '" + std::string(field) + "' of " + table_name;
  if (found == names.end()) {
    std::string known;
    for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
    throw_hdf5_error("read " + label + ": no such field (fields: " + known + ")");
  }
  const auto index = static_cast<unsigned>(found - names.begin());
  Handle member =
      adopt(H5Tget_member_type(type.get(), index), H5Tclose, "get the type of " + label);
  const hsize_t rows = rows_of(dataset, table_name);
  return Field{std::move(dataset), std::move(member), std::string(field), std::move(label), rows};
}

// A compound type holding FIELD alone, as MEMBER_TYPE: reading with it makes HDF5 pick the
// field out by name and convert it.
Handle make_field_type(const Field& field, hid_t member_type) {
  Handle memory = adopt(H5Tcreate(H5T_COMPOUND, H5Tget_size(member_type)), H5Tclose,
                        "create a datatype to read " + field.label);
  check(H5Tinsert(memory.get(), field.name.c_str(), 0, member_type),
        "create a datatype to read " + field.label);
  return memory;
}

void read_field(const Field& field, hid_t memory_type, void* buffer) {
  if (field.rows == 0) return;
  check(H5Dread(field.dataset.id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer),
        "read " + field.label);
}

void require_kind(const Field& field, bool allowed, std::string_view wanted) {
  if (!allowed) {
    throw_hdf5_error("read " + field.label + " as " + std::string(wanted) + ": it holds " +
                     type_name(field.type.get()));
  }
}

// Gives back the strings HDF5 allocated for a variable-length read, however the read ends.
struct ReclaimGuard {
  hid_t type;
  hid_t space;
  void* buffer;
  ~ReclaimGuard() { H5Dvlen_reclaim(type, space, H5P_DEFAULT, buffer); }
};

std::vector<std::string> read_variable_strings(const Field& field) {
  Handle member = make_string_type(H5Tget_cset(field.type.get()));
  Handle memory = make_field_type(field, member.get());
  Handle space = adopt(H5Screate_simple(1, &field.rows, nullptr), H5Sclose,
                       "create a dataspace to read " + field.label);
  std::vector<char*> pointers(field.rows, nullptr);
  std::vector<std::string> values;
  values.reserve(field.rows);
  {
    const ReclaimGuard guard{memory.get(), space.get(), pointers.data()};
    read_field(field, memory.get(), pointers.data());
    for (const char* pointer : pointers) values.emplace_back(pointer != nullptr ? pointer : "");
  }
  return values;
}

std::vector<std::string> read_fixed_strings(const Field& field) {
  const std::size_t width = H5Tget_size(field.type.get());
  Handle memory = make_field_type(field, field.type.get());
  std::vector<char> buffer(field.rows * width);
  read_field(field, memory.get(), buffer.data());
  std::vector<std::string> values;
  values.reserve(field.rows);
  for (std::size_t row = 0; row < field.rows; ++row) {
    const char* begin = buffer.data() + row * width;
    values.emplace_back(begin, strnlen(begin, width));
  }
  return values;
}

std::vector<std::string> read_string_field(const Field& field) {
  require_kind(field, H5Tget_class(field.type.get()) == H5T_STRING, "string");
  const htri_t variable = H5Tis_variable_str(field.type.get());
  return check_tri(variable, "inspect " + field.label) ? read_variable_strings(field)
                                                       : read_fixed_strings(field);
}

std::vector<bool> read_bool_field(const Field& field) {
  require_kind(field, is_bool_type(field.type.get()), "bool");
  Handle member = make_bool_type(false);
  Handle memory = make_field_type(field, member.get());
  std::vector<std::int8_t> buffer(field.rows);
  read_field(field, memory.get(), buffer.data());
  return std::vector<bool>(buffer.begin(), buffer.end());
}

template <class T>
std::vector<T> read_numeric_field(const Field& field) {
  const H5T_class_t kind = H5Tget_class(field.type.get());
  const bool allowed =
      std::is_floating_point_v<T> ? kind == H5T_INTEGER || kind == H5T_FLOAT : kind == H5T_INTEGER;
  require_kind(field, allowed, NumericType<T>::kName);
  Handle memory = make_field_type(field, NumericType<T>::native());
  std::vector<T> values(field.rows);
  read_field(field, memory.get(), values.data());
  return values;
}

}  // namespace

void write_table(Location loc, std::string_view name, const Table& table) {
  table.check_rectangular();
  const CompoundLayout layout = make_compound_layout(table.schema());
  const std::string label = "table " + child_name(loc.id(), name);
  const hsize_t rows = table.num_rows();
  Handle space =
      adopt(H5Screate_simple(1, &rows, nullptr), H5Sclose, "create the dataspace of " + label);
  Handle creation = make_table_layout(rows, layout.row_bytes, label);
  Dataset dataset = create_dataset(loc, name, layout.stored.get(), space.get(), creation.get());
  if (rows == 0) return;
  const std::vector<std::byte> packed = pack_rows(table, layout);
  check(H5Dwrite(dataset.id(), layout.memory.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()),
        "write " + label);
}

template <ColumnValue T>
std::vector<T> read_column(Location loc, std::string_view table, std::string_view field) {
  const Field opened = open_field(loc, table, field);
  if constexpr (std::is_same_v<T, std::string>) {
    return read_string_field(opened);
  } else if constexpr (std::is_same_v<T, bool>) {
    return read_bool_field(opened);
  } else {
    return read_numeric_field<T>(opened);
  }
}

template std::vector<std::int8_t> read_column(Location, std::string_view, std::string_view);
template std::vector<std::int16_t> read_column(Location, std::string_view, std::string_view);
template std::vector<std::int32_t> read_column(Location, std::string_view, std::string_view);
template std::vector<std::int64_t> read_column(Location, std::string_view, std::string_view);
template std::vector<std::uint8_t> read_column(Location, std::string_view, std::string_view);
template std::vector<float> read_column(Location, std::string_view, std::string_view);
template std::vector<double> read_column(Location, std::string_view, std::string_view);
template std::vector<bool> read_column(Location, std::string_view, std::string_view);
template std::vector<std::string> read_column(Location, std::string_view, std::string_view);

Table read_table(Location loc, std::string_view name) {
  const Dataset dataset = open_dataset(loc, name);
  const std::string label = object_name(dataset.id());
  Handle type = adopt(H5Dget_type(dataset.id()), H5Tclose, "get the type of " + label);
  Table table;
  for (const ColumnSpec& column : schema_of(type.get(), label)) {
    std::visit(
        [&](auto& values) {
          using T = typename std::decay_t<decltype(values)>::value_type;
          values = read_column<T>(loc, name, column.name);
        },
        table.add_column(column.name, column.type));
  }
  return table;
}

hsize_t table_rows(Location loc, std::string_view table) {
  const Dataset dataset = open_dataset(loc, table);
  return rows_of(dataset, object_name(dataset.id()));
}

std::vector<std::string> table_fields(Location loc, std::string_view table) {
  const Dataset dataset = open_dataset(loc, table);
  const std::string label = object_name(dataset.id());
  Handle type = adopt(H5Dget_type(dataset.id()), H5Tclose, "get the type of " + label);
  return field_names(type.get(), label);
}

}  // namespace uavmarl::h5
