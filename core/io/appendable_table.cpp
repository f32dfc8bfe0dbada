#include "core/io/appendable_table.h"

#include <algorithm>
#include <stdexcept>

#include "core/io/check.h"
#include "core/io/layout.h"

namespace uavmarl::h5 {
namespace {

std::string describe_schema(const Schema& schema) {
  std::string text;
  for (const ColumnSpec& column : schema) {
    text +=
        (text.empty() ? "" : ", ") + column.name + ":" + std::string(column_type_name(column.type));
  }
  return text;
}

void require_extendible(const Dataset& dataset, const std::string& label) {
  Handle space = adopt(H5Dget_space(dataset.id()), H5Sclose, "get the dataspace of " + label);
  hsize_t max_rows = 0;
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank != 1 || H5Sget_simple_extent_dims(space.get(), nullptr, &max_rows) < 0 ||
      max_rows != H5S_UNLIMITED) {
    throw_hdf5_error("append to " + label + ": it is not a 1-D extendible table");
  }
}

}  // namespace

AppendableTable::AppendableTable(Dataset dataset, Schema schema, hsize_t rows)
    : dataset_(std::move(dataset)),
      schema_(std::move(schema)),
      layout_(make_compound_layout(schema_)),
      rows_(rows),
      label_("table " + object_name(dataset_.id())) {}

AppendableTable AppendableTable::create(Location loc, std::string_view name, const Schema& schema) {
  const Table validated(schema);  // rejects bad or repeated column names
  const CompoundLayout layout = make_compound_layout(schema);
  const std::string label = "table " + child_name(loc.id(), name);
  const hsize_t rows = 0;
  const hsize_t max_rows = H5S_UNLIMITED;
  Handle space =
      adopt(H5Screate_simple(1, &rows, &max_rows), H5Sclose, "create the dataspace of " + label);
  const hsize_t chunk_rows = std::max<std::size_t>(1, kAppendChunkBytes / layout.row_bytes);
  Handle creation = make_compressed_layout({chunk_rows}, label);
  Dataset dataset = create_dataset(loc, name, layout.stored.get(), space.get(), creation.get());
  return AppendableTable(std::move(dataset), schema, 0);
}

AppendableTable AppendableTable::open(Location loc, std::string_view name) {
  Dataset dataset = open_dataset(loc, name);
  const std::string label = "table " + object_name(dataset.id());
  require_extendible(dataset, label);
  Handle type = adopt(H5Dget_type(dataset.id()), H5Tclose, "get the type of " + label);
  Schema schema = schema_of(type.get(), label);
  const hsize_t rows = dataset.dims().front();
  return AppendableTable(std::move(dataset), std::move(schema), rows);
}

void AppendableTable::append(const std::vector<Cell>& row) {
  Table table(schema_);
  table.add_row(row);
  append(table);
}

void AppendableTable::append(const Table& table) {
  if (table.schema() != schema_) {
    throw std::invalid_argument("rows for " + label_ + " have columns (" +
                                describe_schema(table.schema()) + "), the table has (" +
                                describe_schema(schema_) + ")");
  }
  table.check_rectangular();
  const hsize_t count = table.num_rows();
  if (count == 0) return;
  const hsize_t new_rows = rows_ + count;
  check(H5Dset_extent(dataset_.id(), &new_rows), "extend " + label_);
  Handle file_space =
      adopt(H5Dget_space(dataset_.id()), H5Sclose, "get the dataspace of " + label_);
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &rows_, nullptr, &count, nullptr),
        "select the new rows of " + label_);
  Handle memory_space = adopt(H5Screate_simple(1, &count, nullptr), H5Sclose,
                              "create a dataspace for rows of " + label_);
  const std::vector<std::byte> packed = pack_rows(table, layout_);
  check(H5Dwrite(dataset_.id(), layout_.memory.get(), memory_space.get(), file_space.get(),
                 H5P_DEFAULT, packed.data()),
        "write rows " + std::to_string(rows_) + ".." + std::to_string(new_rows - 1) + " of " +
            label_);
  rows_ = new_rows;
  check(H5Fflush(dataset_.id(), H5F_SCOPE_LOCAL), "flush " + label_);
}

void AppendableTable::truncate(hsize_t rows) {
  if (rows >= rows_) return;
  check(H5Dset_extent(dataset_.id(), &rows), "truncate " + label_);
  rows_ = rows;
  check(H5Fflush(dataset_.id(), H5F_SCOPE_LOCAL), "flush " + label_);
}

}  // namespace uavmarl::h5
