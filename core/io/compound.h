// Internal to core/io: the bridge between a Table's columns and an HDF5 compound type,
// shared by write_table, the table readers and AppendableTable. Rows are packed (no
// padding) with plain field names, which is what h5py turns into a clean numpy record
// array and pandas into a clean frame.
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <string_view>
#include <vector>

#include "core/io/column.h"
#include "core/io/handle.h"
#include "core/io/table.h"

namespace uavmarl::h5 {

struct CompoundLayout {
  Handle memory;  // native member types, what pack_rows() fills
  Handle stored;  // little-endian standard member types, what files hold
  std::vector<std::size_t> offsets;
  std::size_t row_bytes = 0;
};

// The member type of one column, in memory (native) or for files (standard).
Handle make_member_type(ColumnType type, bool stored);

// Throws std::invalid_argument for an empty schema (HDF5 has no empty compound type).
CompoundLayout make_compound_layout(const Schema& schema);

// TABLE's rows in LAYOUT.memory's format. String cells point into TABLE, which must outlive
// the buffer and stay unchanged while it is written.
std::vector<std::byte> pack_rows(const Table& table, const CompoundLayout& layout);

// The schema of a stored compound type; throws RunError naming WHAT and the field if a
// member has a type no Table column can hold.
Schema schema_of(hid_t compound_type, std::string_view what);

// The compound dataset's field names, in stored order.
std::vector<std::string> field_names(hid_t compound_type, std::string_view what);

}  // namespace uavmarl::h5
