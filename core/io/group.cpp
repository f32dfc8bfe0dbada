#include "core/io/group.h"

#include "core/io/check.h"
#include "core/io/layout.h"

namespace uavmarl::h5 {
namespace {

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* names) noexcept {
  try {
    static_cast<std::vector<std::string>*>(names)->emplace_back(name);
    return 0;
  } catch (...) {
    return -1;
  }
}

// Whether LOC/PATH resolves to an object (a dangling soft link does not).
bool link_resolves(hid_t loc, const std::string& path) {
  if (H5Lexists(loc, path.c_str(), H5P_DEFAULT) <= 0) return false;
  return H5Oexists_by_name(loc, path.c_str(), H5P_DEFAULT) > 0;
}

bool is_group(hid_t loc, const std::string& path) {
  const hid_t object = H5Oopen(loc, path.c_str(), H5P_DEFAULT);
  if (object < 0) return false;
  Handle owned(object, H5Oclose);
  return H5Iget_type(object) == H5I_GROUP;
}

}  // namespace

Group create_group(Location loc, std::string_view path) {
  const std::string name = child_name(loc.id(), path);
  Handle links = make_link_plist(name);
  const std::string path_text(path);
  return Group(adopt(H5Gcreate2(loc.id(), path_text.c_str(), links.get(), H5P_DEFAULT, H5P_DEFAULT),
                     H5Gclose, "create group " + name));
}

Group open_group(Location loc, std::string_view path) {
  const std::string path_text(path);
  return Group(adopt(H5Gopen2(loc.id(), path_text.c_str(), H5P_DEFAULT), H5Gclose,
                     "open group " + child_name(loc.id(), path)));
}

Group require_group(Location loc, std::string_view path) {
  return exists(loc, path) ? open_group(loc, path) : create_group(loc, path);
}

bool names_group(Location loc, std::string_view path) {
  return exists(loc, path) && is_group(loc.id(), std::string(path));
}

bool exists(Location loc, std::string_view path) {
  std::string prefix = path.starts_with('/') ? "/" : "";
  std::size_t begin = prefix.size();
  while (begin < path.size()) {
    std::size_t end = path.find('/', begin);
    if (end == std::string_view::npos) end = path.size();
    if (end > begin) {
      if (!prefix.empty() && prefix.back() != '/') prefix += '/';
      prefix.append(path.substr(begin, end - begin));
      if (!link_resolves(loc.id(), prefix)) return false;
      if (end < path.size() && !is_group(loc.id(), prefix)) return false;
    }
    begin = end + 1;
  }
  H5Eclear2(H5E_DEFAULT);
  return true;
}

std::vector<std::string> list_members(Location group) {
  std::vector<std::string> names;
  hsize_t index = 0;
  check(H5Literate(group.id(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_name, &names),
        "list the members of " + object_name(group.id()));
  return names;
}

}  // namespace uavmarl::h5
