#include "core/io/layout.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "core/io/check.h"

namespace uavmarl::h5 {
namespace {

std::size_t chunk_bytes(const std::vector<hsize_t>& chunk, std::size_t element_bytes) {
  return std::accumulate(chunk.begin(), chunk.end(), element_bytes,
                         [](std::size_t bytes, hsize_t extent) { return bytes * extent; });
}

}  // namespace

std::vector<hsize_t> choose_chunk(const std::vector<hsize_t>& dims, std::size_t element_bytes,
                                  std::size_t target_bytes) {
  std::vector<hsize_t> chunk = dims;
  while (chunk_bytes(chunk, element_bytes) > target_bytes) {
    auto largest = std::max_element(chunk.begin(), chunk.end());
    if (*largest <= 1) break;
    *largest = (*largest + 1) / 2;
  }
  return chunk;
}

Handle make_compressed_layout(const std::vector<hsize_t>& chunk, std::string_view what) {
  const std::string name(what);
  Handle plist = adopt(H5Pcreate(H5P_DATASET_CREATE), H5Pclose,
                       "create dataset creation properties for " + name);
  check(H5Pset_chunk(plist.get(), static_cast<int>(chunk.size()), chunk.data()),
        "set the chunk size of " + name);
  check(H5Pset_shuffle(plist.get()), "enable the shuffle filter on " + name);
  check(H5Pset_deflate(plist.get(), kGzipLevel), "enable gzip compression on " + name);
  return plist;
}

Handle make_contiguous_layout(std::string_view what) {
  Handle plist = adopt(H5Pcreate(H5P_DATASET_CREATE), H5Pclose,
                       "create dataset creation properties for " + std::string(what));
  check(H5Pset_layout(plist.get(), H5D_CONTIGUOUS),
        "set a contiguous layout for " + std::string(what));
  return plist;
}

Handle make_link_plist(std::string_view what) {
  Handle plist = adopt(H5Pcreate(H5P_LINK_CREATE), H5Pclose,
                       "create link creation properties for " + std::string(what));
  check(H5Pset_create_intermediate_group(plist.get(), 1),
        "enable intermediate groups for " + std::string(what));
  return plist;
}

}  // namespace uavmarl::h5
