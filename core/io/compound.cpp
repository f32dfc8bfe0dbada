#include "core/io/compound.h"

#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/io/check.h"
#include "core/io/types.h"

namespace uavmarl::h5 {
namespace {

template <class T>
Handle copy_numeric_type(bool stored) {
  return adopt(H5Tcopy(stored ? NumericType<T>::stored() : NumericType<T>::native()), H5Tclose,
               std::string("copy the ") + NumericType<T>::kName + " datatype");
}

// One column's values into the packed rows at OFFSET.
struct ColumnPacker {
  std::size_t offset;
  std::size_t row_bytes;
  std::byte* rows;

  template <class T>
  void operator()(const std::vector<T>& values) const {
    for (std::size_t row = 0; row < values.size(); ++row) {
      std::byte* target = rows + row * row_bytes + offset;
      if constexpr (std::is_same_v<T, bool>) {
        const auto value = static_cast<std::int8_t>(values[row] ? 1 : 0);
        std::memcpy(target, &value, sizeof value);
      } else if constexpr (std::is_same_v<T, std::string>) {
        const char* value = values[row].c_str();
        std::memcpy(target, &value, sizeof value);
      } else {
        std::memcpy(target, &values[row], sizeof(T));
      }
    }
  }
};

std::optional<ColumnType> integer_column_type(hid_t type) {
  const bool is_signed = H5Tget_sign(type) == H5T_SGN_2;
  switch (H5Tget_size(type)) {
    case 1:
      return is_signed ? ColumnType::kInt8 : ColumnType::kUInt8;
    case 2:
      return is_signed ? std::optional(ColumnType::kInt16) : std::nullopt;
    case 4:
      return is_signed ? std::optional(ColumnType::kInt32) : std::nullopt;
    case 8:
      return is_signed ? std::optional(ColumnType::kInt64) : std::nullopt;
    default:
      return std::nullopt;
  }
}

std::optional<ColumnType> column_type_of_member(hid_t type) {
  switch (H5Tget_class(type)) {
    case H5T_INTEGER:
      return integer_column_type(type);
    case H5T_FLOAT:
      if (H5Tget_size(type) == 4) return ColumnType::kFloat32;
      if (H5Tget_size(type) == 8) return ColumnType::kFloat64;
      return std::nullopt;
    case H5T_ENUM:
      return is_bool_type(type) ? std::optional(ColumnType::kBool) : std::nullopt;
    case H5T_STRING:
      return ColumnType::kString;
    default:
      return std::nullopt;
  }
}

void require_compound(hid_t type, std::string_view what) {
  if (H5Tget_class(type) != H5T_COMPOUND) {
    throw_hdf5_error("read " + std::string(what) + " as a table: it holds " + type_name(type));
  }
}

}  // namespace

Handle make_member_type(ColumnType type, bool stored) {
  switch (type) {
    case ColumnType::kInt8:
      return copy_numeric_type<std::int8_t>(stored);
    case ColumnType::kInt16:
      return copy_numeric_type<std::int16_t>(stored);
    case ColumnType::kInt32:
      return copy_numeric_type<std::int32_t>(stored);
    case ColumnType::kInt64:
      return copy_numeric_type<std::int64_t>(stored);
    case ColumnType::kUInt8:
      return copy_numeric_type<std::uint8_t>(stored);
    case ColumnType::kFloat32:
      return copy_numeric_type<float>(stored);
    case ColumnType::kFloat64:
      return copy_numeric_type<double>(stored);
    case ColumnType::kBool:
      return make_bool_type(stored);
    case ColumnType::kString:
      return make_string_type();
  }
  throw std::invalid_argument("unknown table column type");
}

CompoundLayout make_compound_layout(const Schema& schema) {
  if (schema.empty()) throw std::invalid_argument("a table needs at least one column");
  std::vector<Handle> memory_members;
  std::vector<Handle> stored_members;
  CompoundLayout layout;
  for (const ColumnSpec& column : schema) {
    memory_members.push_back(make_member_type(column.type, false));
    stored_members.push_back(make_member_type(column.type, true));
    layout.offsets.push_back(layout.row_bytes);
    layout.row_bytes += H5Tget_size(memory_members.back().get());
  }
  layout.memory =
      adopt(H5Tcreate(H5T_COMPOUND, layout.row_bytes), H5Tclose, "create a compound datatype");
  layout.stored =
      adopt(H5Tcreate(H5T_COMPOUND, layout.row_bytes), H5Tclose, "create a compound datatype");
  for (std::size_t i = 0; i < schema.size(); ++i) {
    const std::string what = "add field '" + schema[i].name + "' to a compound datatype";
    const char* name = schema[i].name.c_str();
    check(H5Tinsert(layout.memory.get(), name, layout.offsets[i], memory_members[i].get()), what);
    check(H5Tinsert(layout.stored.get(), name, layout.offsets[i], stored_members[i].get()), what);
  }
  return layout;
}

std::vector<std::byte> pack_rows(const Table& table, const CompoundLayout& layout) {
  std::vector<std::byte> rows(table.num_rows() * layout.row_bytes);
  for (std::size_t column = 0; column < table.num_columns(); ++column) {
    std::visit(ColumnPacker{layout.offsets.at(column), layout.row_bytes, rows.data()},
               table.column_data(column));
  }
  return rows;
}

std::vector<std::string> field_names(hid_t compound_type, std::string_view what) {
  require_compound(compound_type, what);
  const int count = H5Tget_nmembers(compound_type);
  if (count < 0) throw_hdf5_error("count the fields of " + std::string(what));
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i) {
    char* name = H5Tget_member_name(compound_type, static_cast<unsigned>(i));
    if (name == nullptr) throw_hdf5_error("get a field name of " + std::string(what));
    names.emplace_back(name);
    H5free_memory(name);
  }
  return names;
}

Schema schema_of(hid_t compound_type, std::string_view what) {
  const std::vector<std::string> names = field_names(compound_type, what);
  Schema schema;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string field = "field '" + names[i] + "' of " + std::string(what);
    Handle member = adopt(H5Tget_member_type(compound_type, static_cast<unsigned>(i)), H5Tclose,
                          "get the type of " + field);
    const std::optional<ColumnType> type = column_type_of_member(member.get());
    if (!type) {
      throw_hdf5_error("read " + field + ": its type " + type_name(member.get()) +
                       " is not a table column type");
    }
    schema.push_back({names[i], *type});
  }
  return schema;
}

}  // namespace uavmarl::h5
