#include "core/checkpoint/rng_io.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "core/io/array.h"

namespace uavmarl {

void save_rng(h5::Location group, std::string_view name, const Rng& rng) {
  const Rng::State& state = rng.state();
  h5::write_array<uint64_t>(group, name, state.data(), {state.size()});
}

void load_rng(h5::Location group, std::string_view name, Rng& rng) {
  const auto stored = h5::read_array<uint64_t>(group, name);
  Rng::State state{};
  if (stored.data.size() != state.size()) {
    throw RunError("checkpoint: '" + std::string(name) + "' holds " +
                   std::to_string(stored.data.size()) + " words; an RNG state has " +
                   std::to_string(state.size()));
  }
  std::copy(stored.data.begin(), stored.data.end(), state.begin());
  rng.set_state(state);
}

}  // namespace uavmarl
