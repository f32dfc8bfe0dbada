// How datasets are laid out on disk, decided in one place for tables and arrays alike:
// chunked, shuffle then gzip level 4 (results/README.md), chunks sized to stay well inside
// HDF5's 1 MiB chunk cache. Empty datasets are contiguous, since a chunk cannot be
// larger than a fixed extent of zero.
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <string_view>
#include <vector>

#include "core/io/handle.h"

namespace uavmarl::h5 {

inline constexpr unsigned kGzipLevel = 4;
inline constexpr std::size_t kTableChunkBytes = 64 * 1024;
inline constexpr std::size_t kArrayChunkBytes = 256 * 1024;
// Appended tables rewrite their last chunk on every flush: keep it small.
inline constexpr std::size_t kAppendChunkBytes = 16 * 1024;

// Chunk dimensions: DIMS halved along their largest extent until the chunk holds at most
// TARGET_BYTES (and at least one element). DIMS must all be non-zero.
std::vector<hsize_t> choose_chunk(const std::vector<hsize_t>& dims, std::size_t element_bytes,
                                  std::size_t target_bytes);

// Dataset creation properties: chunked with CHUNK, shuffle, gzip. WHAT names the dataset.
Handle make_compressed_layout(const std::vector<hsize_t>& chunk, std::string_view what);

// Dataset creation properties for a contiguous, uncompressed dataset (the empty case).
Handle make_contiguous_layout(std::string_view what);

// Link creation properties that create missing intermediate groups ("eval/trajectories/0").
Handle make_link_plist(std::string_view what);

}  // namespace uavmarl::h5
