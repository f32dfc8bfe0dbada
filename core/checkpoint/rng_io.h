// An Rng's state in a checkpoint group: dataset NAME, its four 64-bit words, so a resumed
// run continues the same random stream.
#pragma once

#include <string_view>

#include "core/io/location.h"
#include "core/random/rng.h"

namespace uavmarl {

void save_rng(h5::Location group, std::string_view name, const Rng& rng);
// Throws RunError naming the dataset when it does not hold exactly one state.
void load_rng(h5::Location group, std::string_view name, Rng& rng);

}  // namespace uavmarl
