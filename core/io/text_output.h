// A text output (the facility CSV of `uavmarl scenario --osm`) is written like a result
// file (core/io/atomic_file.h): whole, as NAME.partial, then renamed, so a reader never
// sees half a file and an existing file is replaced only when asked and only once the new
// one is complete.
#pragma once

#include <filesystem>
#include <string_view>

#include "core/io/atomic_file.h"

namespace uavmarl::io {

// Throws UsageError for a path that cannot be written (see prepare_output_path), RunError
// when writing or renaming fails; the partial file is removed either way.
void write_text_atomically(const std::filesystem::path& final_path, std::string_view text,
                           h5::ExistingFile existing);

}  // namespace uavmarl::io
