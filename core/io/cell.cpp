#include "core/io/cell.h"

#include <array>

namespace uavmarl::h5 {

std::string_view cell_kind(const Cell& cell) {
  constexpr std::array<std::string_view, std::variant_size_v<Cell>> kKinds = {
      "an integer", "a real", "a bool", "a string"};
  return kKinds[cell.index()];
}

}  // namespace uavmarl::h5
